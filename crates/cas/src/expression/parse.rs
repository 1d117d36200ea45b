//! A recursive-descent parser for the ASCII input form, with equations.
//!
//! Grammar (`^` and `**` are the same operator, right-associative; there is
//! no implicit multiplication):
//!
//! ```text
//! statement := expr [ "=" expr ]
//! expr      := term { ("+" | "-") term }
//! term      := unary { ("*" | "/") unary }
//! unary     := ("-" | "+") unary | power
//! power     := primary [ ("^" | "**") unary ]
//! primary   := number | name [ "'"… "(" args ")" ] | "(" expr ")"
//! number    := digits [ "." digits ] [ ("e" | "E") [sign] digits ]
//! ```
//!
//! Integers are exact; a number with a decimal point or exponent is a float.
//! `sin`, `cos`, `tan`, `atan`, `exp`, `log`, `abs`, `sign`, `atan2`,
//! `heaviside`, `dirac`, `sinh`, `cosh` and `sqrt` are known functions, and the name `pi` is
//! the constant π (unless a symbol of that name is declared with
//! [`parse_with`]); any other name followed by
//! parentheses is an undefined function of one argument, and primes before
//! the parenthesis differentiate it: `y''(t)` is ÿ(t), `y'(0)` is ẏ(0).
//!
//! Invariant: parsing never panics and never overflows the stack — nesting
//! deeper than [`MAX_DEPTH`] is a [`ParseError::TooDeep`] — and every
//! arithmetic step uses the checked constructors, so `1/0` is an error.

use std::collections::HashMap;

use symlab_poly::Rational;

use crate::assume::sym;
use crate::canonical;
use crate::equation::Equation;
use crate::error::{MathError, ParseError};
use crate::expr::{Expr, FunctionKind};

/// The deepest nesting of parentheses, unary signs and powers accepted.
pub const MAX_DEPTH: usize = 200;

/// What a text parsed to: an expression or an equation.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Parsed {
    /// An expression such as `5*x1 + 3*x2`.
    Expr(Expr),
    /// An equation such as `5*x1 + 3*x2 = 10`.
    Equation(Equation),
}

/// Parses an expression or an equation; symbols are created without
/// assumptions.
///
/// ```
/// use symlab_cas::{eq, parse, syms, Parsed};
/// let [x1, x2] = syms!(x1, x2);
/// assert_eq!(parse("5*x1 + 3*x2 = 10"), Ok(Parsed::Equation(eq(5 * x1 + 3 * x2, 10))));
/// let error = parse("5*x1 +").unwrap_err();
/// assert_eq!(error.to_string(), "parse error at byte 6: expected an expression");
/// ```
pub fn parse(text: &str) -> Result<Parsed, ParseError> {
    parse_with(text, &[])
}

/// Like [`parse`], but names of the given `symbols` refer to them (with their
/// assumptions) instead of to fresh assumption-free symbols.
pub fn parse_with(text: &str, symbols: &[Expr]) -> Result<Parsed, ParseError> {
    let known = symbols
        .iter()
        .filter_map(|&symbol| {
            symbol
                .as_symbol()
                .map(|data| (data.name().to_string(), symbol))
        })
        .collect();
    let mut parser = Parser {
        text: text.as_bytes(),
        position: 0,
        depth: 0,
        known,
    };
    let lhs = parser.expr()?;
    parser.skip_space();
    let result = if parser.eat(b"=") {
        let rhs = parser.expr()?;
        Parsed::Equation(Equation { lhs, rhs })
    } else {
        Parsed::Expr(lhs)
    };
    parser.skip_space();
    if parser.position < parser.text.len() {
        return Err(parser.expected("an operator or the end of the input"));
    }
    Ok(result)
}

/// Parses an expression; an equation is an error.
pub fn parse_expr(text: &str) -> Result<Expr, ParseError> {
    match parse(text)? {
        Parsed::Expr(value) => Ok(value),
        Parsed::Equation(_) => Err(ParseError::Unexpected {
            position: text.find('=').unwrap_or(0),
            expected: "an expression without `=`".into(),
        }),
    }
}

struct Parser<'a> {
    text: &'a [u8],
    position: usize,
    depth: usize,
    known: HashMap<String, Expr>,
}

impl Parser<'_> {
    fn skip_space(&mut self) {
        while self
            .text
            .get(self.position)
            .is_some_and(u8::is_ascii_whitespace)
        {
            self.position += 1;
        }
    }

    fn peek(&self) -> Option<u8> {
        self.text.get(self.position).copied()
    }

    fn eat(&mut self, token: &[u8]) -> bool {
        self.skip_space();
        if self.text[self.position..].starts_with(token) {
            self.position += token.len();
            true
        } else {
            false
        }
    }

    fn expected(&self, what: &str) -> ParseError {
        ParseError::Unexpected {
            position: self.position,
            expected: what.into(),
        }
    }

    fn math(&self, position: usize, result: Result<Expr, MathError>) -> Result<Expr, ParseError> {
        result.map_err(|source| ParseError::Math { position, source })
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            Err(ParseError::TooDeep {
                position: self.position,
                limit: MAX_DEPTH,
            })
        } else {
            Ok(())
        }
    }

    fn expr(&mut self) -> Result<Expr, ParseError> {
        let mut value = self.term()?;
        loop {
            self.skip_space();
            let position = self.position;
            if self.eat(b"+") {
                let right = self.term()?;
                value = self.math(position, canonical::add(&[value, right]))?;
            } else if self.eat(b"-") {
                let right = self.term()?;
                value = self.math(position, canonical::sub(value, right))?;
            } else {
                return Ok(value);
            }
        }
    }

    fn term(&mut self) -> Result<Expr, ParseError> {
        let mut value = self.unary()?;
        loop {
            self.skip_space();
            let position = self.position;
            if self.text[self.position..].starts_with(b"**") {
                return Ok(value);
            }
            if self.eat(b"*") {
                let right = self.unary()?;
                value = self.math(position, canonical::mul(&[value, right]))?;
            } else if self.eat(b"/") {
                let right = self.unary()?;
                value = self.math(position, canonical::div(value, right))?;
            } else {
                return Ok(value);
            }
        }
    }

    fn unary(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        self.skip_space();
        let position = self.position;
        let result = if self.eat(b"-") {
            let inner = self.unary()?;
            self.math(position, canonical::neg(inner))
        } else if self.eat(b"+") {
            self.unary()
        } else {
            self.power()
        };
        self.depth -= 1;
        result
    }

    fn power(&mut self) -> Result<Expr, ParseError> {
        let base = self.primary()?;
        self.skip_space();
        let position = self.position;
        if self.eat(b"**") || self.eat(b"^") {
            let exponent = self.unary()?;
            return self.math(position, canonical::pow(base, exponent));
        }
        Ok(base)
    }

    fn primary(&mut self) -> Result<Expr, ParseError> {
        self.skip_space();
        match self.peek() {
            Some(b'(') => {
                self.enter()?;
                self.position += 1;
                let inner = self.expr()?;
                if !self.eat(b")") {
                    return Err(self.expected("`)`"));
                }
                self.depth -= 1;
                Ok(inner)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() || c == b'_' => self.name(),
            _ => Err(self.expected("an expression")),
        }
    }

    fn digits(&mut self) -> usize {
        let start = self.position;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.position += 1;
        }
        self.position - start
    }

    fn number(&mut self) -> Result<Expr, ParseError> {
        let start = self.position;
        let mut is_float = false;
        let integer_digits = self.digits();
        if self.peek() == Some(b'.') {
            is_float = true;
            self.position += 1;
            if self.digits() == 0 && integer_digits == 0 {
                return Err(self.expected("digits"));
            }
        }
        if matches!(self.peek(), Some(b'e' | b'E')) {
            let save = self.position;
            self.position += 1;
            if matches!(self.peek(), Some(b'+' | b'-')) {
                self.position += 1;
            }
            if self.digits() == 0 {
                // Not an exponent after all (e.g. `2e` is not a number).
                self.position = save;
            } else {
                is_float = true;
            }
        }
        let text = std::str::from_utf8(&self.text[start..self.position]).unwrap_or_default();
        if is_float {
            let value: f64 = text.parse().map_err(|_| ParseError::Unexpected {
                position: start,
                expected: "a number".into(),
            })?;
            self.math(start, Expr::float(value))
        } else {
            Rational::parse(text)
                .map(Expr::rational)
                .ok_or_else(|| ParseError::Unexpected {
                    position: start,
                    expected: "a number".into(),
                })
        }
    }

    fn name(&mut self) -> Result<Expr, ParseError> {
        let start = self.position;
        while self
            .peek()
            .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_')
        {
            self.position += 1;
        }
        let name = std::str::from_utf8(&self.text[start..self.position])
            .unwrap_or_default()
            .to_string();
        let mut primes = 0u32;
        while self.peek() == Some(b'\'') {
            primes += 1;
            self.position += 1;
        }
        self.skip_space();
        if self.peek() != Some(b'(') {
            if primes > 0 {
                return Err(self.expected("`(` after the primes of a derivative"));
            }
            // `pi` is the constant π unless the caller declared a symbol of that name.
            return Ok(self.known.get(&name).copied().unwrap_or_else(|| {
                if name == crate::expr::Constant::Pi.name() {
                    crate::constant::pi()
                } else {
                    sym(&name)
                }
            }));
        }
        self.enter()?;
        self.position += 1;
        let mut args = vec![self.expr()?];
        while self.eat(b",") {
            args.push(self.expr()?);
        }
        if !self.eat(b")") {
            return Err(self.expected("`,` or `)`"));
        }
        self.depth -= 1;
        let kind = FunctionKind::from_name(&name);
        let built_in = name == "sqrt";
        if primes > 0 || (kind.is_none() && !built_in) {
            if args.len() != 1 {
                return Err(ParseError::Unexpected {
                    position: start,
                    expected: format!("one argument for the undefined function `{name}`"),
                });
            }
            return Ok(canonical::applied(&name, primes, args[0]));
        }
        let expected_arity = kind.map_or(1, FunctionKind::arity);
        if args.len() != expected_arity {
            return Err(ParseError::Unexpected {
                position: start,
                expected: format!("{expected_arity} argument(s) for `{name}`"),
            });
        }
        match kind {
            Some(kind) => self.math(start, canonical::function(kind, &args)),
            None => {
                let half = Expr::rational(Rational::new(1, 2).unwrap_or_default());
                self.math(start, canonical::pow(args[0], half))
            }
        }
    }
}
