//! Author-written LaTeX math (the `$…$` and `$$…$$` of the book's prose) converted to Typst math.
//!
//! The book's authors write the LaTeX subset that lab reports use: Greek letters, sub- and
//! superscripts, fractions, roots, accents (dots for time derivatives), named operators, font
//! commands, delimiters with `\left`/`\right`, spacing, and the `matrix`, `cases` and `aligned`
//! environments. [`latex_to_typst`] parses that subset into Typst math syntax. No converter crate
//! is used: the maintained ones either emit Typst that needs their own Typst package at compile
//! time (mitex) or are JavaScript (tex2typst); the subset here is small and fully tested.
//!
//! **Invariant:** the output is valid inside `$ … $` and never depends on a Typst package: every
//! atom is separated from the next by a space (so adjacent letters never merge into a Typst
//! identifier and ASCII shorthands such as `->` never form by accident), scripts are attached
//! to their base without a space, and every literal character that is syntax in Typst math
//! (`/ , ; " # $ \ _ ^ &`) is escaped. A command outside the subset is an error, never dropped.

use std::fmt;
use symlab_outputs::typst_string;

/// Why a formula could not be converted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LatexError {
    /// What went wrong, in words.
    pub message: String,
}

impl fmt::Display for LatexError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(&self.message)
    }
}

impl std::error::Error for LatexError {}

fn error<T>(message: impl Into<String>) -> Result<T, LatexError> {
    Err(LatexError {
        message: message.into(),
    })
}

/// Converts LaTeX math (without its `$` delimiters) to Typst math (without `$`).
///
/// ```
/// use symlab_pdf::latex_to_typst;
/// assert_eq!(latex_to_typst(r"\frac{1}{2}\dot{y}").unwrap(), "frac(1, 2) dot(y)");
/// assert!(latex_to_typst(r"\unknowncommand x").is_err());
/// ```
pub fn latex_to_typst(latex: &str) -> Result<String, LatexError> {
    let tokens = tokenize(latex)?;
    let mut parser = Parser {
        tokens,
        position: 0,
    };
    let body = parser.sequence(Stop::End)?;
    if parser.position < parser.tokens.len() {
        return error(format!(
            "unexpected `{}`",
            parser.tokens[parser.position].source()
        ));
    }
    Ok(body)
}

#[derive(Debug, Clone, PartialEq)]
enum Token {
    /// `\name` (letters) or `\` followed by one other character.
    Command(String),
    BeginGroup,
    EndGroup,
    Superscript,
    Subscript,
    Alignment,
    /// A run of digits with at most one decimal point inside it.
    Number(String),
    Letter(char),
    Other(char),
    Space,
}

impl Token {
    fn source(&self) -> String {
        match self {
            Token::Command(name) => format!("\\{name}"),
            Token::BeginGroup => "{".into(),
            Token::EndGroup => "}".into(),
            Token::Superscript => "^".into(),
            Token::Subscript => "_".into(),
            Token::Alignment => "&".into(),
            Token::Number(digits) => digits.clone(),
            Token::Letter(character) | Token::Other(character) => character.to_string(),
            Token::Space => " ".into(),
        }
    }
}

fn tokenize(latex: &str) -> Result<Vec<Token>, LatexError> {
    let characters: Vec<char> = latex.chars().collect();
    let mut tokens = Vec::new();
    let mut index = 0;
    while index < characters.len() {
        let character = characters[index];
        index += 1;
        let token = match character {
            '\\' => {
                let Some(&next) = characters.get(index) else {
                    return error("the formula ends with a lone `\\`");
                };
                if next.is_ascii_alphabetic() {
                    let start = index;
                    while index < characters.len() && characters[index].is_ascii_alphabetic() {
                        index += 1;
                    }
                    Token::Command(characters[start..index].iter().collect())
                } else {
                    index += 1;
                    Token::Command(next.to_string())
                }
            }
            '{' => Token::BeginGroup,
            '}' => Token::EndGroup,
            '^' => Token::Superscript,
            '_' => Token::Subscript,
            '&' => Token::Alignment,
            '%' => return error("`%` starts a LaTeX comment, which a formula cannot hold"),
            digit if digit.is_ascii_digit() => {
                let mut number = digit.to_string();
                while index < characters.len() {
                    let next = characters[index];
                    let decimal_point = next == '.'
                        && !number.contains('.')
                        && characters.get(index + 1).is_some_and(char::is_ascii_digit);
                    if next.is_ascii_digit() || decimal_point {
                        number.push(next);
                        index += 1;
                    } else {
                        break;
                    }
                }
                Token::Number(number)
            }
            whitespace if whitespace.is_whitespace() => {
                while index < characters.len() && characters[index].is_whitespace() {
                    index += 1;
                }
                Token::Space
            }
            letter if letter.is_alphabetic() => Token::Letter(letter),
            other => Token::Other(other),
        };
        tokens.push(token);
    }
    Ok(tokens)
}

/// Where a sequence of atoms ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stop {
    /// The end of the formula.
    End,
    /// A closing `}`.
    Group,
    /// A closing `]` (the optional argument of `\sqrt`).
    Bracket,
    /// `\right`.
    Right,
    /// `&`, `\\` or `\end` inside an environment.
    Cell,
}

struct Parser {
    tokens: Vec<Token>,
    position: usize,
}

/// An environment's body: rows of cells.
type Rows = Vec<Vec<String>>;

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.position)
    }

    fn next(&mut self) -> Option<Token> {
        let token = self.tokens.get(self.position).cloned();
        self.position += 1;
        token
    }

    fn skip_spaces(&mut self) {
        while self.peek() == Some(&Token::Space) {
            self.position += 1;
        }
    }

    /// Parses atoms until `stop`, joined by spaces; the stop token itself is not consumed.
    fn sequence(&mut self, stop: Stop) -> Result<String, LatexError> {
        let mut atoms: Vec<Atom> = Vec::new();
        let joined = |atoms: &[Atom]| {
            atoms
                .iter()
                .map(|atom| atom.text.as_str())
                .collect::<Vec<_>>()
                .join(" ")
        };
        loop {
            let Some(token) = self.peek().cloned() else {
                return match stop {
                    Stop::End | Stop::Cell => Ok(joined(&atoms)),
                    Stop::Group => error("a `{` is not closed"),
                    Stop::Bracket => error("a `[` after `\\sqrt` is not closed"),
                    Stop::Right => error("a `\\left` has no `\\right`"),
                };
            };
            match (&token, stop) {
                (Token::EndGroup, Stop::Group) => return Ok(joined(&atoms)),
                (Token::EndGroup, _) => return error("a `}` closes nothing"),
                (Token::Other(']'), Stop::Bracket) => return Ok(joined(&atoms)),
                (Token::Command(name), Stop::Right) if name == "right" => {
                    return Ok(joined(&atoms));
                }
                (Token::Alignment, Stop::Cell) => return Ok(joined(&atoms)),
                (Token::Command(name), Stop::Cell) if name == "\\" || name == "end" => {
                    return Ok(joined(&atoms));
                }
                _ => {}
            }
            match token {
                Token::Space => {
                    self.position += 1;
                }
                Token::Superscript | Token::Subscript => {
                    self.position += 1;
                    let script = self.script_argument()?;
                    let marker = if token == Token::Superscript {
                        '^'
                    } else {
                        '_'
                    };
                    let base = atoms
                        .pop()
                        .map(Atom::into_base)
                        .unwrap_or_else(|| "zws".into());
                    atoms.push(Atom::single(format!("{base}{marker}({script})")));
                }
                Token::Other('\'') => {
                    // A prime attaches to its base like a script.
                    self.position += 1;
                    let base = atoms
                        .pop()
                        .map(Atom::into_base)
                        .unwrap_or_else(|| "zws".into());
                    atoms.push(Atom::single(format!("{base}'")));
                }
                Token::Command(ref name) if name == "\\" => {
                    self.position += 1;
                    atoms.push(Atom::single("\\\n".to_string()));
                }
                Token::Alignment => {
                    self.position += 1;
                    atoms.push(Atom::single("&".to_string()));
                }
                Token::BeginGroup => {
                    self.position += 1;
                    let inner = self.sequence(Stop::Group)?;
                    self.position += 1;
                    atoms.push(Atom {
                        multi_atom_group: inner.contains(' '),
                        text: if inner.is_empty() {
                            "zws".into()
                        } else {
                            inner
                        },
                    });
                }
                Token::Command(ref name) if name == "right" => {
                    return error("a `\\right` has no `\\left`");
                }
                Token::Command(ref name) if name == "end" => {
                    return error("an `\\end` has no `\\begin`");
                }
                _ => {
                    let atom = self.atom()?;
                    if !atom.is_empty() {
                        atoms.push(Atom::single(atom));
                    }
                }
            }
        }
    }

    /// The argument of `^` or `_`: one token, or a group. `x^23` means x² followed by 3 in
    /// LaTeX: only the first digit is the script.
    fn script_argument(&mut self) -> Result<String, LatexError> {
        self.single_argument("a `^` or `_` has nothing after it")
    }

    /// One argument as TeX reads it: a group, one atom, or the first digit of a number (the
    /// other digits stay for what follows). `missing` is the error when nothing is left.
    fn single_argument(&mut self, missing: &str) -> Result<String, LatexError> {
        self.skip_spaces();
        match self.peek() {
            None => error(missing),
            Some(Token::Number(digits)) => {
                let digits = digits.clone();
                let first: String = digits.chars().take(1).collect();
                let rest: String = digits.chars().skip(1).collect();
                if rest.is_empty() {
                    self.position += 1;
                } else {
                    self.tokens[self.position] = Token::Number(rest);
                }
                Ok(first)
            }
            Some(_) => self.group_or_atom(),
        }
    }

    /// A `{…}` group's contents (the braces only delimit), or one atom.
    fn group_or_atom(&mut self) -> Result<String, LatexError> {
        if self.peek() == Some(&Token::BeginGroup) {
            self.position += 1;
            let inner = self.sequence(Stop::Group)?;
            self.position += 1;
            Ok(if inner.is_empty() {
                "zws".into()
            } else {
                inner
            })
        } else {
            self.atom()
        }
    }

    /// A required argument: a `{…}` group or a single token (`\frac12` takes the digits one
    /// at a time, as TeX does).
    fn argument(&mut self) -> Result<String, LatexError> {
        self.single_argument("a command is missing its argument")
    }

    /// A raw-text argument (`\text{…}`, `\operatorname{…}`, environment names).
    fn text_argument(&mut self) -> Result<String, LatexError> {
        self.skip_spaces();
        if self.next() != Some(Token::BeginGroup) {
            return error("a text argument must be in braces");
        }
        let mut text = String::new();
        let mut depth = 0usize;
        loop {
            match self.next() {
                None => return error("a `{` is not closed"),
                Some(Token::BeginGroup) => {
                    depth += 1;
                }
                Some(Token::EndGroup) if depth == 0 => return Ok(text),
                Some(Token::EndGroup) => depth -= 1,
                Some(Token::Command(name)) => match name.as_str() {
                    "," | ";" | ":" | " " | "quad" | "qquad" => text.push(' '),
                    "%" | "&" | "_" | "#" | "$" | "{" | "}" => text.push_str(&name),
                    other => {
                        return error(format!(
                            "`\\{other}` inside text is not supported; end the text first"
                        ));
                    }
                },
                Some(Token::Space) => text.push(' '),
                Some(token) => text.push_str(&token.source()),
            }
        }
    }

    /// One atom (a symbol, a number, a group, or a command with its arguments).
    fn atom(&mut self) -> Result<String, LatexError> {
        let Some(token) = self.next() else {
            return error("the formula ended where an expression was expected");
        };
        Ok(match token {
            Token::BeginGroup => {
                self.position -= 1;
                self.group_or_atom()?
            }
            Token::Number(digits) => digits,
            Token::Letter(letter) => letter.to_string(),
            Token::Other(character) => other_character(character)?,
            Token::Command(name) => self.command(&name)?,
            Token::Space => String::new(),
            Token::EndGroup | Token::Superscript | Token::Subscript | Token::Alignment => {
                return error(format!("unexpected `{}`", token.source()));
            }
        })
    }

    fn command(&mut self, name: &str) -> Result<String, LatexError> {
        if let Some(symbol) = symbol(name) {
            return Ok(symbol.to_string());
        }
        if let Some(operator) = named_operator(name) {
            return Ok(operator.to_string());
        }
        if let Some(accent) = accent(name) {
            let argument = self.argument()?;
            return Ok(format!("{accent}({argument})"));
        }
        if let Some(style) = font_style(name) {
            let argument = self.argument()?;
            return Ok(format!("{style}({argument})"));
        }
        Ok(match name {
            "frac" | "dfrac" | "tfrac" | "cfrac" => {
                let numerator = self.argument()?;
                let denominator = self.argument()?;
                let fraction = format!("frac({numerator}, {denominator})");
                match name {
                    "dfrac" => format!("display({fraction})"),
                    "tfrac" => format!("inline({fraction})"),
                    _ => fraction,
                }
            }
            "binom" => {
                let top = self.argument()?;
                let bottom = self.argument()?;
                format!("binom({top}, {bottom})")
            }
            "sqrt" => {
                self.skip_spaces();
                if self.peek() == Some(&Token::Other('[')) {
                    self.position += 1;
                    let index = self.sequence(Stop::Bracket)?;
                    self.position += 1;
                    let radicand = self.argument()?;
                    format!("root({index}, {radicand})")
                } else {
                    let radicand = self.argument()?;
                    format!("sqrt({radicand})")
                }
            }
            "text" | "textrm" | "textnormal" | "mbox" | "textit" | "textbf" => {
                let text = self.text_argument()?;
                let quoted = typst_string(&text);
                match name {
                    "textit" => format!("italic({quoted})"),
                    "textbf" => format!("bold({quoted})"),
                    _ => quoted,
                }
            }
            "operatorname" => {
                let text = self.text_argument()?;
                format!("op({})", typst_string(text.trim()))
            }
            "mathrm" | "rm" if self.peek_is_group() => {
                let text = self.text_argument()?;
                upright_text(&text)
            }
            "mathrm" | "rm" => {
                let argument = self.argument()?;
                format!("upright({argument})")
            }
            "left" => {
                let open = self.delimiter()?;
                let inner = self.sequence(Stop::Right)?;
                self.position += 1;
                let close = self.delimiter()?;
                format!("lr({open} {inner} {close})")
            }
            "big" | "Big" | "bigg" | "Bigg" | "bigl" | "bigr" | "Bigl" | "Bigr" | "biggl"
            | "biggr" | "Biggl" | "Biggr" => {
                let delimiter = self.delimiter()?;
                if delimiter.is_empty() {
                    String::new()
                } else {
                    let size = match name.trim_end_matches(['l', 'r']) {
                        "big" => "120%",
                        "Big" => "180%",
                        "bigg" => "240%",
                        _ => "300%",
                    };
                    format!("lr({delimiter}, size: #{size})")
                }
            }
            "middle" => self.delimiter()?,
            "begin" => self.environment()?,
            "tag" => {
                let tag = self.text_argument()?;
                format!("#h(1fr) ({})", escape_characters(&tag))
            }
            "not" => {
                let negated = self.atom()?;
                match negated.as_str() {
                    "=" => "eq.not".to_string(),
                    "in" => "in.not".to_string(),
                    "equiv" => "equiv.not".to_string(),
                    other => format!("cancel({other})"),
                }
            }
            "limits" | "nolimits" | "displaystyle" | "textstyle" | "nonumber" | "notag" => {
                String::new()
            }
            other => return error(format!("`\\{other}` is not supported by the PDF converter")),
        })
    }

    fn peek_is_group(&mut self) -> bool {
        self.skip_spaces();
        self.peek() == Some(&Token::BeginGroup)
    }

    /// The delimiter after `\left`, `\right`, `\big` and friends, as Typst math.
    fn delimiter(&mut self) -> Result<String, LatexError> {
        self.skip_spaces();
        let Some(token) = self.next() else {
            return error("`\\left` or `\\right` needs a delimiter");
        };
        Ok(match token {
            Token::Other('.') => String::new(),
            Token::Other('(') => "(".into(),
            Token::Other(')') => ")".into(),
            Token::Other('[') => "[".into(),
            Token::Other(']') => "]".into(),
            Token::Other('|') => "|".into(),
            Token::Other('/') => "\\/".into(),
            Token::Command(name) => match name.as_str() {
                "{" | "lbrace" => "{".into(),
                "}" | "rbrace" => "}".into(),
                "|" | "Vert" | "lVert" | "rVert" => "‖".into(),
                "vert" | "lvert" | "rvert" | "mid" => "|".into(),
                "langle" => "chevron.l".into(),
                "rangle" => "chevron.r".into(),
                "lfloor" => "floor.l".into(),
                "rfloor" => "floor.r".into(),
                "lceil" => "ceil.l".into(),
                "rceil" => "ceil.r".into(),
                other => return error(format!("`\\{other}` is not a delimiter")),
            },
            other => return error(format!("`{}` is not a delimiter", other.source())),
        })
    }

    /// `\begin{name} … \end{name}`, after `\begin`.
    fn environment(&mut self) -> Result<String, LatexError> {
        let name = self.text_argument()?;
        let rows = self.rows(&name)?;
        let end = self.text_argument()?;
        if end != name {
            return error(format!("`\\begin{{{name}}}` is closed by `\\end{{{end}}}`"));
        }
        let delimiter = match name.as_str() {
            "matrix" | "smallmatrix" => Some("#none"),
            "pmatrix" => Some("\"(\""),
            "bmatrix" => Some("\"[\""),
            "Bmatrix" => Some("\"{\""),
            "vmatrix" => Some("\"|\""),
            "Vmatrix" => Some("bar.v.double"),
            _ => None,
        };
        if let Some(delimiter) = delimiter {
            let body: Vec<String> = rows.iter().map(|row| row.join(", ")).collect();
            return Ok(format!("mat(delim: {delimiter}, {})", body.join("; ")));
        }
        match name.as_str() {
            "cases" => {
                let body: Vec<String> = rows.iter().map(|row| row.join(" & ")).collect();
                Ok(format!("cases({})", body.join(", ")))
            }
            "aligned" | "align" | "align*" | "gathered" | "split" | "array" | "eqnarray" => {
                let body: Vec<String> = rows.iter().map(|row| row.join(" & ")).collect();
                Ok(body.join(" \\\n"))
            }
            other => error(format!(
                "the environment `{other}` is not supported by the PDF converter"
            )),
        }
    }

    /// The rows of an environment up to (and including) its `\end`.
    fn rows(&mut self, name: &str) -> Result<Rows, LatexError> {
        if name == "array" {
            // The column specification is layout only.
            self.text_argument()?;
        }
        let mut rows: Rows = vec![Vec::new()];
        loop {
            let cell = self.sequence(Stop::Cell)?;
            rows.last_mut().expect("rows is never empty").push(cell);
            match self.next() {
                Some(Token::Alignment) => {}
                Some(Token::Command(command)) if command == "\\" => rows.push(Vec::new()),
                Some(Token::Command(command)) if command == "end" => break,
                _ => return error(format!("`\\begin{{{name}}}` has no `\\end{{{name}}}`")),
            }
        }
        // A trailing `\\` before `\end` leaves an empty last row.
        if rows
            .last()
            .is_some_and(|row| row.iter().all(String::is_empty))
            && rows.len() > 1
        {
            rows.pop();
        }
        Ok(rows)
    }
}

/// One atom of a sequence, in Typst syntax.
struct Atom {
    text: String,
    /// A LaTeX `{…}` group of several atoms: braces are invisible in LaTeX, so such a group is
    /// spliced into the sequence as it is, unless a script makes it a base.
    multi_atom_group: bool,
}

impl Atom {
    fn single(text: String) -> Atom {
        Atom {
            text,
            multi_atom_group: false,
        }
    }

    /// The atom as the base of a script: a multi-atom group becomes one unit without visible
    /// delimiters (an inline equation in a box).
    fn into_base(self) -> String {
        if self.multi_atom_group {
            format!("#box($ {} $)", self.text)
        } else {
            self.text
        }
    }
}

/// A literal character of the formula, escaped where it is Typst syntax.
fn other_character(character: char) -> Result<String, LatexError> {
    Ok(match character {
        '/' | ',' | ';' | '"' | '#' | '$' | '\\' => format!("\\{character}"),
        '~' => "space.nobreak".to_string(),
        '*' => "ast".to_string(),
        '(' | ')' | '[' | ']' | '|' | '+' | '-' | '=' | '<' | '>' | '!' | '?' | ':' | '.' => {
            character.to_string()
        }
        '@' => "\\@".to_string(),
        other if other.is_ascii() => return error(format!("unexpected character `{other}`")),
        // Non-ASCII characters (α, ≤, −, …) are symbols in Typst math as they are.
        other => other.to_string(),
    })
}

/// `\mathrm{…}`: single letters upright, longer text as an upright string.
fn upright_text(text: &str) -> String {
    let text = text.trim();
    if text.chars().count() == 1 {
        format!("upright({})", typst_string(text))
    } else {
        typst_string(text)
    }
}

/// Escapes characters that are syntax in Typst math, for text placed outside a string.
fn escape_characters(text: &str) -> String {
    text.chars()
        .map(|character| match character {
            '/' | ',' | ';' | '"' | '#' | '$' | '\\' | '_' | '^' | '&' | '*' => {
                format!("\\{character}")
            }
            other => other.to_string(),
        })
        .collect()
}

fn accent(name: &str) -> Option<&'static str> {
    Some(match name {
        "dot" => "dot",
        "ddot" => "dot.double",
        "dddot" => "dot.triple",
        "hat" | "widehat" => "hat",
        "tilde" | "widetilde" => "tilde",
        "bar" => "macron",
        "vec" => "arrow",
        "overline" => "overline",
        "underline" => "underline",
        "check" => "caron",
        "breve" => "breve",
        "acute" => "acute",
        "grave" => "grave",
        "overbrace" => "overbrace",
        "underbrace" => "underbrace",
        "cancel" => "cancel",
        _ => return None,
    })
}

fn font_style(name: &str) -> Option<&'static str> {
    Some(match name {
        "mathbf" | "boldsymbol" | "bm" => "bold",
        "mathbb" => "bb",
        "mathcal" => "cal",
        "mathfrak" => "frak",
        "mathsf" => "sans",
        "mathtt" => "mono",
        "mathit" => "italic",
        _ => return None,
    })
}

fn named_operator(name: &str) -> Option<&'static str> {
    Some(match name {
        "sin" => "sin",
        "cos" => "cos",
        "tan" => "tan",
        "cot" => "cot",
        "sec" => "sec",
        "csc" => "csc",
        "arcsin" => "arcsin",
        "arccos" => "arccos",
        "arctan" => "arctan",
        "sinh" => "sinh",
        "cosh" => "cosh",
        "tanh" => "tanh",
        "exp" => "exp",
        "log" => "log",
        "ln" => "ln",
        "lg" => "lg",
        "det" => "det",
        "dim" => "dim",
        "ker" => "ker",
        "deg" => "deg",
        "arg" => "arg",
        "gcd" => "gcd",
        "max" => "max",
        "min" => "min",
        "sup" => "sup",
        "inf" => "inf",
        "lim" => "lim",
        "liminf" => "liminf",
        "limsup" => "limsup",
        "Pr" => "Pr",
        "mod" | "bmod" => "mod",
        "tr" => "tr",
        "Re" => "Re",
        "Im" => "Im",
        _ => return None,
    })
}

fn symbol(name: &str) -> Option<&'static str> {
    Some(match name {
        // Greek, lower case (LaTeX's \phi is the straight ϕ, \varphi the curly φ).
        "alpha" => "alpha",
        "beta" => "beta",
        "gamma" => "gamma",
        "delta" => "delta",
        "epsilon" => "epsilon.alt",
        "varepsilon" => "epsilon",
        "zeta" => "zeta",
        "eta" => "eta",
        "theta" => "theta",
        "vartheta" => "theta.alt",
        "iota" => "iota",
        "kappa" => "kappa",
        "lambda" => "lambda",
        "mu" => "mu",
        "nu" => "nu",
        "xi" => "xi",
        "pi" => "pi",
        "varpi" => "pi.alt",
        "rho" => "rho",
        "varrho" => "rho.alt",
        "sigma" => "sigma",
        "varsigma" => "sigma.alt",
        "tau" => "tau",
        "upsilon" => "upsilon",
        "phi" => "phi.alt",
        "varphi" => "phi",
        "chi" => "chi",
        "psi" => "psi",
        "omega" => "omega",
        // Greek, upper case.
        "Gamma" => "Gamma",
        "Delta" => "Delta",
        "Theta" => "Theta",
        "Lambda" => "Lambda",
        "Xi" => "Xi",
        "Pi" => "Pi",
        "Sigma" => "Sigma",
        "Upsilon" => "Upsilon",
        "Phi" => "Phi",
        "Psi" => "Psi",
        "Omega" => "Omega",
        // Binary operators and relations.
        "cdot" => "dot.op",
        "times" => "times",
        "div" => "div",
        "pm" => "plus.minus",
        "mp" => "minus.plus",
        "ast" => "ast",
        "star" => "star.op",
        "circ" => "circle.stroked.tiny",
        "bullet" => "bullet",
        "oplus" => "plus.o",
        "otimes" => "times.o",
        "le" | "leq" => "lt.eq",
        "ge" | "geq" => "gt.eq",
        "ll" => "lt.double",
        "gg" => "gt.double",
        "ne" | "neq" => "eq.not",
        "approx" => "approx",
        "sim" => "tilde.op",
        "simeq" => "tilde.eq",
        "cong" => "tilde.equiv",
        "equiv" => "equiv",
        "propto" => "prop",
        "coloneqq" | "coloneq" => "colon.eq",
        "in" => "in",
        "notin" => "in.not",
        "ni" => "in.rev",
        "subset" => "subset",
        "subseteq" => "subset.eq",
        "supset" => "supset",
        "supseteq" => "supset.eq",
        "cup" => "union",
        "cap" => "inter",
        "setminus" => "without",
        "emptyset" | "varnothing" => "emptyset",
        "mid" => "divides",
        "parallel" => "parallel",
        "perp" => "perp",
        "wedge" | "land" => "and",
        "vee" | "lor" => "or",
        "neg" | "lnot" => "not",
        "forall" => "forall",
        "exists" => "exists",
        // Arrows.
        "to" | "rightarrow" => "arrow.r",
        "gets" | "leftarrow" => "arrow.l",
        "leftrightarrow" => "arrow.l.r",
        "Rightarrow" | "implies" => "arrow.r.double",
        "Leftarrow" => "arrow.l.double",
        "Leftrightarrow" | "iff" => "arrow.l.r.double",
        "mapsto" => "arrow.r.bar",
        "longrightarrow" => "arrow.r.long",
        "uparrow" => "arrow.t",
        "downarrow" => "arrow.b",
        // Big operators and calculus.
        "sum" => "sum",
        "prod" => "product",
        "int" => "integral",
        "iint" => "integral.double",
        "oint" => "integral.cont",
        "partial" => "partial",
        "nabla" => "nabla",
        "infty" => "infinity",
        // Dots, delimiters and other symbols.
        "dots" | "ldots" => "dots.h",
        "cdots" => "dots.h.c",
        "vdots" => "dots.v",
        "ddots" => "dots.down",
        "lVert" | "rVert" | "Vert" | "|" => "bar.v.double",
        "lvert" | "rvert" | "vert" => "bar.v",
        "langle" => "chevron.l",
        "rangle" => "chevron.r",
        "lfloor" => "floor.l",
        "rfloor" => "floor.r",
        "lceil" => "ceil.l",
        "rceil" => "ceil.r",
        "{" | "lbrace" => "\\{",
        "}" | "rbrace" => "\\}",
        "ell" => "ell",
        "hbar" => "planck",
        "degree" => "degree",
        "prime" => "prime",
        "angle" => "angle",
        "triangle" => "triangle.stroked.t",
        "square" => "square.stroked",
        "checkmark" => "checkmark",
        "dagger" => "dagger",
        // Spacing.
        "," | "thinspace" => "thin",
        ":" | ">" | "medspace" => "med",
        ";" | "thickspace" => "thick",
        "!" => "#h(-0.1667em)",
        " " => "space",
        "quad" => "quad",
        "qquad" => "wide",
        // Escaped characters.
        "%" => "%",
        "&" => "\\&",
        "_" => "\\_",
        "#" => "\\#",
        "$" => "\\$",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One case per line: the LaTeX the book's authors write and the Typst it must become,
    /// derived by hand from Typst's math syntax (names from Typst's symbol module).
    #[test]
    fn conversions() {
        let cases: &[(&str, &str)] = &[
            (r"x_1", "x_(1)"),
            (r"x_{12}", "x_(12)"),
            (r"x^23", "x^(2) 3"),
            (r"ab", "a b"),
            (r"3.5x", "3.5 x"),
            (
                r"\frac{1}{2}\ddot{y} + 2\alpha\dot{y} + 4y = \gamma",
                "frac(1, 2) dot.double(y) + 2 alpha dot(y) + 4 y = gamma",
            ),
            (r"\frac12", "frac(1, 2)"),
            (r"\tfrac{a}{b}", "inline(frac(a, b))"),
            (r"e^{-a t}", "e^(- a t)"),
            (r"\dot{q}_j^2", "dot(q)_(j)^(2)"),
            (r"\sum_{j=1}^{n} k_j", "sum_(j = 1)^(n) k_(j)"),
            (r"\sqrt{\omega^4} = \omega^2", "sqrt(omega^(4)) = omega^(2)"),
            (r"\sqrt[3]{x}", "root(3, x)"),
            (
                r"\phi \varphi \epsilon \varepsilon",
                "phi.alt phi epsilon.alt epsilon",
            ),
            (r"\alpha \in (0, 1)", "alpha in ( 0 \\, 1 )"),
            (r"x \ge 0", "x gt.eq 0"),
            (r"a \cdot b \times c", "a dot.op b times c"),
            (
                r"\lVert A x - b \rVert",
                "bar.v.double A x - b bar.v.double",
            ),
            (r"\left( \frac{a}{b} \right)", "lr(( frac(a, b) ))"),
            (r"\left. f \right|_{0}", "lr( f |)_(0)"),
            (r"\mathbb{R}^n", "bb(R)^(n)"),
            (r"\mathrm{d}t", "upright(\"d\") t"),
            (r"\mathrm{rank}", "\"rank\""),
            (r"\operatorname{rank}(A)", "op(\"rank\") ( A )"),
            (r"\text{if } x", "\"if \" x"),
            (r"\sin(3\omega t)", "sin ( 3 omega t )"),
            (
                r"5x_1 + 3x_2 = 10,\qquad 2x_1",
                "5 x_(1) + 3 x_(2) = 10 \\, wide 2 x_(1)",
            ),
            (r"a/b", "a \\/ b"),
            (
                r"\begin{bmatrix} 1 & 2 \\ 3 & 4 \end{bmatrix}",
                "mat(delim: \"[\", 1, 2; 3, 4)",
            ),
            (
                r"\begin{pmatrix} a \\ b \\ \end{pmatrix}",
                "mat(delim: \"(\", a; b)",
            ),
            (
                r"\begin{cases} 1 & t > 0 \\ 0 & t < 0 \end{cases}",
                "cases(1 & t > 0, 0 & t < 0)",
            ),
            (
                r"\begin{aligned} a &= b \\ c &= d \end{aligned}",
                "a & = b \\\nc & = d",
            ),
            (r"f \mapsto \hat f", "f arrow.r.bar hat(f)"),
            (r"\{1, 2\}", "\\{ 1 \\, 2 \\}"),
            (r"x'", "x'"),
            (r"{a+b}^2 c", "#box($ a + b $)^(2) c"),
            (r"{a+b} c", "a + b c"),
            (r"\not= ", "eq.not"),
            (r"\det(A) \neq 0", "det ( A ) eq.not 0"),
            (r"α ≤ 1", "α ≤ 1"),
            (r"{}^2 x", "zws^(2) x"),
        ];
        let mut failures = Vec::new();
        for (latex, expected) in cases {
            match latex_to_typst(latex) {
                Ok(typst) if typst == *expected => {}
                Ok(typst) => failures.push(format!(
                    "{latex}\n  got      {typst}\n  expected {expected}"
                )),
                Err(error) => failures.push(format!("{latex}\n  failed: {error}")),
            }
        }
        assert!(failures.is_empty(), "\n{}", failures.join("\n"));
    }

    #[test]
    fn what_cannot_be_converted_is_an_error_that_says_what() {
        let cases: &[(&str, &str)] = &[
            (r"\foo x", "`\\foo` is not supported"),
            (r"\frac{1}{2", "a `{` is not closed"),
            (r"a } b", "a `}` closes nothing"),
            (r"\left( x", "a `\\left` has no `\\right`"),
            (r"\begin{matrix} 1 \end{pmatrix}", "is closed by"),
            (
                r"\begin{tabular} 1 \end{tabular}",
                "`tabular` is not supported",
            ),
            (r"x^", "has nothing after it"),
            (r"50 \% \text{ of } \alpha", "supported"),
        ];
        for (latex, expected) in cases {
            match latex_to_typst(latex) {
                Ok(typst) if expected == &"supported" => {
                    assert_eq!(typst, "50 % \" of \" alpha", "{latex}");
                }
                Ok(typst) => panic!("{latex} converted to {typst}"),
                Err(error) => assert!(
                    error.message.contains(expected),
                    "{latex}: {error} does not contain {expected}"
                ),
            }
        }
    }
}
