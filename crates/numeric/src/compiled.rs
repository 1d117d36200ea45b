//! Compiled evaluation: expressions turned into straight-line code over a flat array of f64
//! registers, for right-hand sides that are evaluated millions of times.
//!
//! Compilation walks the expression DAG once in post-order. Because the engine hash-conses
//! expressions, equal subexpressions are the same handle, so each is computed once and kept in
//! its own register: common subexpressions are shared across all outputs for free.
//!
//! A sum is one `LinearCombination` instruction over a side table of (register, factor) terms,
//! and sin and cos of one argument are one `sin_cos` call, so the double pendulum's right-hand
//! side is 18 instructions (BENCHMARKS.md has the timings).
//!
//! **Invariant:** an instruction only reads registers written by earlier instructions (or the
//! inputs, registers `0..n_inputs`), so one forward pass evaluates everything; evaluation
//! allocates nothing. Every register index in an instruction, a term or an output is below
//! `n_registers`, and every term range lies inside `terms`: `compile` checks this once
//! ([`CompiledFunction::check_indices`]), which is what lets the evaluation loop read and write
//! registers without bounds checks.

use std::collections::HashMap;

use symlab_cas::{Expr, FunctionKind, Number, View};

use crate::NumericError;

/// One step of a compiled function. `target` and the operands are register indices.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Instruction {
    /// `target = left / right` (a factor with exponent −1 in a product).
    Divide {
        target: usize,
        left: usize,
        right: usize,
    },
    Square {
        target: usize,
        operand: usize,
    },
    Reciprocal {
        target: usize,
        operand: usize,
    },
    /// Both `sin` and `cos` of one operand, as one call (they share the argument reduction).
    SinCos {
        sine: usize,
        cosine: usize,
        operand: usize,
    },
    /// `target = constant + Σ factorᵢ · registers[operandᵢ]`, the terms being
    /// `terms[first_term..first_term + n_terms]` of the function, added in order (the order
    /// `eval_f64` adds them in, so a sum is bit-for-bit the engine's). A whole sum is one
    /// instruction: one dispatch instead of one per term.
    LinearCombination {
        target: usize,
        constant: f64,
        first_term: usize,
        n_terms: usize,
    },
    Multiply {
        target: usize,
        left: usize,
        right: usize,
    },
    Scale {
        target: usize,
        operand: usize,
        factor: f64,
    },
    PowerInteger {
        target: usize,
        base: usize,
        exponent: i32,
    },
    Sqrt {
        target: usize,
        operand: usize,
    },
    PowerReal {
        target: usize,
        base: usize,
        exponent: f64,
    },
    PowerGeneral {
        target: usize,
        base: usize,
        exponent: usize,
    },
    Unary {
        target: usize,
        operand: usize,
        /// A one-argument kind with a value everywhere it is compiled: never `Atan2` (its own
        /// instruction) nor `Dirac` (a compile error); see [`ApplyUnary`].
        function: FunctionKind,
    },
    Atan2 {
        target: usize,
        y: usize,
        x: usize,
    },
}

/// A vector of expressions compiled for fast numeric evaluation at many points.
#[derive(Debug, Clone, PartialEq)]
pub struct CompiledFunction {
    n_inputs: usize,
    n_registers: usize,
    /// Registers holding numbers, set once when an evaluator is made.
    constants: Vec<(usize, f64)>,
    instructions: Vec<Instruction>,
    /// The `(operand register, factor)` terms of all `LinearCombination` instructions.
    terms: Vec<(usize, f64)>,
    outputs: Vec<usize>,
}

impl CompiledFunction {
    /// Compiles `outputs` as functions of `inputs` (symbols, coordinates such as φ₁(t) or
    /// velocities such as φ̇₁: anything that is a leaf of the expressions).
    ///
    /// An error names a leaf that is not among the inputs, or a function that has no numeric
    /// value (the Dirac delta).
    pub fn compile(outputs: &[Expr], inputs: &[Expr]) -> Result<CompiledFunction, NumericError> {
        let mut compiler = Compiler {
            registers: HashMap::new(),
            instructions: Vec::new(),
            constants: Vec::new(),
            terms: Vec::new(),
            n_registers: inputs.len(),
        };
        for (index, input) in inputs.iter().enumerate() {
            compiler.registers.entry(*input).or_insert(index);
        }
        let mut output_registers = Vec::with_capacity(outputs.len());
        for output in outputs {
            output_registers.push(compiler.register_of(*output)?);
        }
        let function = CompiledFunction {
            n_inputs: inputs.len(),
            n_registers: compiler.n_registers,
            constants: compiler.constants,
            instructions: fuse_sines_and_cosines(compiler.instructions),
            terms: compiler.terms,
            outputs: output_registers,
        };
        function.check_indices();
        Ok(function)
    }

    /// Panics unless every register index is below `n_registers` and every term range lies
    /// inside `terms` (the module invariant the unchecked evaluation loop relies on). The
    /// compiler only makes such indices, so a panic here is a bug in the compiler; the check
    /// costs one pass over the instructions per compilation, nothing per evaluation.
    fn check_indices(&self) {
        let n_registers = self.n_registers;
        let in_range = |register: usize| register < n_registers;
        let terms_in_range = |first_term: usize, n_terms: usize| {
            first_term
                .checked_add(n_terms)
                .is_some_and(|end| end <= self.terms.len())
        };
        let valid = |instruction: &Instruction| match *instruction {
            Instruction::Divide {
                target,
                left,
                right,
            }
            | Instruction::Multiply {
                target,
                left,
                right,
            } => in_range(target) && in_range(left) && in_range(right),
            Instruction::Square { target, operand }
            | Instruction::Reciprocal { target, operand }
            | Instruction::Sqrt { target, operand }
            | Instruction::Scale {
                target, operand, ..
            }
            | Instruction::Unary {
                target, operand, ..
            } => in_range(target) && in_range(operand),
            Instruction::SinCos {
                sine,
                cosine,
                operand,
            } => in_range(sine) && in_range(cosine) && in_range(operand),
            Instruction::LinearCombination {
                target,
                first_term,
                n_terms,
                ..
            } => in_range(target) && terms_in_range(first_term, n_terms),
            Instruction::PowerInteger { target, base, .. }
            | Instruction::PowerReal { target, base, .. } => in_range(target) && in_range(base),
            Instruction::PowerGeneral {
                target,
                base,
                exponent,
            } => in_range(target) && in_range(base) && in_range(exponent),
            Instruction::Atan2 { target, y, x } => in_range(target) && in_range(y) && in_range(x),
        };
        assert!(
            self.n_inputs <= n_registers
                && self.instructions.iter().all(valid)
                && self.terms.iter().all(|(operand, _)| in_range(*operand))
                && self.outputs.iter().all(|output| in_range(*output))
                && self
                    .constants
                    .iter()
                    .all(|(register, _)| in_range(*register)),
            "compiled code with a register index out of range (a compiler bug)"
        );
    }

    /// Number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.n_inputs
    }

    /// Number of outputs.
    pub fn n_outputs(&self) -> usize {
        self.outputs.len()
    }

    /// Number of instructions (a measure of the work per evaluation).
    pub fn n_instructions(&self) -> usize {
        self.instructions.len()
    }

    /// A reusable evaluator with its own registers.
    pub fn evaluator(&self) -> Evaluator<'_> {
        let mut registers = vec![0.0; self.n_registers];
        for (register, value) in &self.constants {
            registers[*register] = *value;
        }
        Evaluator {
            function: self,
            registers,
        }
    }

    /// Evaluates once at `inputs` (allocates; use an [`Evaluator`] in loops).
    pub fn eval(&self, inputs: &[f64]) -> Result<Vec<f64>, NumericError> {
        let mut outputs = vec![0.0; self.outputs.len()];
        self.evaluator().eval_into(inputs, &mut outputs)?;
        Ok(outputs)
    }
}

/// Registers for evaluating one [`CompiledFunction`] repeatedly without allocating.
#[derive(Debug, Clone)]
pub struct Evaluator<'a> {
    function: &'a CompiledFunction,
    registers: Vec<f64>,
}

impl Evaluator<'_> {
    /// Evaluates at `inputs`, writing the outputs; the slices' lengths must match the
    /// function's (an error says which does not).
    pub fn eval_into(&mut self, inputs: &[f64], outputs: &mut [f64]) -> Result<(), NumericError> {
        let function = self.function;
        if inputs.len() != function.n_inputs || outputs.len() != function.outputs.len() {
            return Err(NumericError::EvaluationShape {
                inputs: inputs.len(),
                expected_inputs: function.n_inputs,
                outputs: outputs.len(),
                expected_outputs: function.outputs.len(),
            });
        }
        self.run(inputs);
        for (output, register) in outputs.iter_mut().zip(&function.outputs) {
            *output = self.registers[*register];
        }
        Ok(())
    }

    /// One forward pass over the instructions, `inputs.len()` being `n_inputs`.
    ///
    /// The loop reads and writes registers with `get_unchecked`: bounds checks on every operand
    /// were about a tenth of an evaluation of the pendulum's right-hand side (54.3 ns with them,
    /// 50.4 ns without, in the `pendulum_rhs` benchmark).
    fn run(&mut self, inputs: &[f64]) {
        let registers = &mut self.registers[..];
        let terms = &self.function.terms[..];
        assert_eq!(
            registers.len(),
            self.function.n_registers,
            "an evaluator's registers match its function"
        );
        registers[..inputs.len()].copy_from_slice(inputs);
        // SAFETY: `registers` has exactly `n_registers` entries (asserted above; an evaluator
        // allocates that many and never resizes), and `compile` checked that every register
        // index of every instruction is below `n_registers` and every term range lies inside
        // `terms` (`check_indices`). Fields of `CompiledFunction` are private, so nothing
        // changes the instructions after that check.
        unsafe {
            for instruction in &self.function.instructions {
                let value = match *instruction {
                    Instruction::Divide {
                        target,
                        left,
                        right,
                    } => (target, read(registers, left) / read(registers, right)),
                    Instruction::Square { target, operand } => {
                        let value = read(registers, operand);
                        (target, value * value)
                    }
                    Instruction::Reciprocal { target, operand } => {
                        (target, 1.0 / read(registers, operand))
                    }
                    Instruction::SinCos {
                        sine,
                        cosine,
                        operand,
                    } => {
                        let (sin, cos) = read(registers, operand).sin_cos();
                        write(registers, sine, sin);
                        (cosine, cos)
                    }
                    Instruction::LinearCombination {
                        target,
                        constant,
                        first_term,
                        n_terms,
                    } => {
                        let mut total = constant;
                        for &(operand, factor) in
                            terms.get_unchecked(first_term..first_term + n_terms)
                        {
                            total += factor * read(registers, operand);
                        }
                        (target, total)
                    }
                    Instruction::Multiply {
                        target,
                        left,
                        right,
                    } => (target, read(registers, left) * read(registers, right)),
                    Instruction::Scale {
                        target,
                        operand,
                        factor,
                    } => (target, factor * read(registers, operand)),
                    Instruction::PowerInteger {
                        target,
                        base,
                        exponent,
                    } => (target, read(registers, base).powi(exponent)),
                    Instruction::Sqrt { target, operand } => {
                        (target, read(registers, operand).sqrt())
                    }
                    Instruction::PowerReal {
                        target,
                        base,
                        exponent,
                    } => (target, read(registers, base).powf(exponent)),
                    Instruction::PowerGeneral {
                        target,
                        base,
                        exponent,
                    } => (
                        target,
                        read(registers, base).powf(read(registers, exponent)),
                    ),
                    Instruction::Unary {
                        target,
                        operand,
                        function,
                    } => (target, function.apply(read(registers, operand))),
                    Instruction::Atan2 { target, y, x } => {
                        (target, read(registers, y).atan2(read(registers, x)))
                    }
                };
                write(registers, value.0, value.1);
            }
        }
    }
}

/// `registers[index]` without a bounds check.
///
/// # Safety
///
/// `index < registers.len()`.
#[inline(always)]
unsafe fn read(registers: &[f64], index: usize) -> f64 {
    // SAFETY: the caller guarantees the index is in bounds.
    unsafe { *registers.get_unchecked(index) }
}

/// `registers[index] = value` without a bounds check.
///
/// # Safety
///
/// `index < registers.len()`.
#[inline(always)]
unsafe fn write(registers: &mut [f64], index: usize, value: f64) {
    // SAFETY: the caller guarantees the index is in bounds.
    unsafe { *registers.get_unchecked_mut(index) = value }
}

/// The value of a one-argument function at an `f64`, for the evaluation loop's `Unary`
/// instructions (which hold the engine's own [`FunctionKind`]).
trait ApplyUnary {
    /// The function's value at `value`, as `eval_f64` computes it.
    fn apply(self, value: f64) -> f64;
}

impl ApplyUnary for FunctionKind {
    fn apply(self, value: f64) -> f64 {
        match self {
            FunctionKind::Sin => value.sin(),
            FunctionKind::Cos => value.cos(),
            FunctionKind::Tan => value.tan(),
            FunctionKind::Exp => value.exp(),
            FunctionKind::Log => value.ln(),
            FunctionKind::Abs => value.abs(),
            FunctionKind::Sign => {
                if value > 0.0 {
                    1.0
                } else if value < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }
            FunctionKind::Heaviside => {
                if value > 0.0 {
                    1.0
                } else if value < 0.0 {
                    0.0
                } else {
                    0.5
                }
            }
            FunctionKind::Atan => value.atan(),
            FunctionKind::Sinh => value.sinh(),
            FunctionKind::Cosh => value.cosh(),
            FunctionKind::Atan2 | FunctionKind::Dirac => {
                unreachable!("compile emits no Unary instruction for {self:?}")
            }
        }
    }
}

struct Compiler {
    registers: HashMap<Expr, usize>,
    instructions: Vec<Instruction>,
    constants: Vec<(usize, f64)>,
    terms: Vec<(usize, f64)>,
    n_registers: usize,
}

/// Replaces each pair sin(x), cos(x) of the same operand by one `SinCos` at the place of the
/// first of them (its operand is computed by then, and nothing reads the second's register
/// before its own position).
fn fuse_sines_and_cosines(instructions: Vec<Instruction>) -> Vec<Instruction> {
    let unary = |instruction: &Instruction, wanted: FunctionKind| match instruction {
        Instruction::Unary {
            target,
            operand,
            function,
        } if *function == wanted => Some((*target, *operand)),
        _ => None,
    };
    let mut fused: Vec<Option<Instruction>> = instructions.iter().copied().map(Some).collect();
    for first in 0..instructions.len() {
        for (own, other) in [
            (FunctionKind::Sin, FunctionKind::Cos),
            (FunctionKind::Cos, FunctionKind::Sin),
        ] {
            let Some((own_target, operand)) = fused[first]
                .as_ref()
                .and_then(|instruction| unary(instruction, own))
            else {
                continue;
            };
            let partner = (first + 1..instructions.len()).find(|&later| {
                fused[later]
                    .as_ref()
                    .and_then(|instruction| unary(instruction, other))
                    .is_some_and(|(_, later_operand)| later_operand == operand)
            });
            if let Some(later) = partner {
                let (other_target, _) =
                    unary(fused[later].as_ref().expect("found above"), other).expect("found above");
                let (sine, cosine) = if own == FunctionKind::Sin {
                    (own_target, other_target)
                } else {
                    (other_target, own_target)
                };
                fused[first] = Some(Instruction::SinCos {
                    sine,
                    cosine,
                    operand,
                });
                fused[later] = None;
            }
        }
    }
    fused.into_iter().flatten().collect()
}

impl Compiler {
    fn new_register(&mut self) -> usize {
        self.n_registers += 1;
        self.n_registers - 1
    }

    fn constant(&mut self, value: f64) -> usize {
        let target = self.new_register();
        self.constants.push((target, value));
        target
    }

    /// The register holding `expression`, compiling it (and its children, iteratively in
    /// post-order, so deep expressions cannot overflow the stack) if needed.
    fn register_of(&mut self, expression: Expr) -> Result<usize, NumericError> {
        let mut stack = vec![(expression, false)];
        while let Some((current, children_done)) = stack.pop() {
            if self.registers.contains_key(&current) {
                continue;
            }
            if !children_done {
                stack.push((current, true));
                for child in current.children() {
                    if !self.registers.contains_key(&child) {
                        stack.push((child, false));
                    }
                }
                continue;
            }
            let register = self.emit(current)?;
            self.registers.insert(current, register);
        }
        Ok(self.registers[&expression])
    }

    fn emit(&mut self, expression: Expr) -> Result<usize, NumericError> {
        let register = |compiler: &Compiler, child: Expr| compiler.registers[&child];
        Ok(match expression.view() {
            View::Number(number) => self.constant(number_value(number)),
            // A constant (π) is a number to the compiled code.
            View::Symbol(symbol) if symbol.constant().is_some() => {
                self.constant(symbol.constant().map_or(0.0, |constant| constant.value()))
            }
            View::Symbol(_) | View::Applied { .. } => {
                return Err(NumericError::MissingInput {
                    leaf: expression.to_plain(),
                });
            }
            View::Add { constant, terms } => {
                let constant = number_value(constant);
                if terms.is_empty() {
                    return Ok(self.constant(constant));
                }
                let first_term = self.terms.len();
                for term in terms {
                    let operand = register(self, term.rest);
                    self.terms.push((operand, number_of(term.coefficient)));
                }
                let target = self.new_register();
                self.instructions.push(Instruction::LinearCombination {
                    target,
                    constant,
                    first_term,
                    n_terms: terms.len(),
                });
                target
            }
            View::Mul {
                coefficient,
                factors,
            } => {
                // Factors with exponent −1 divide instead of multiplying by a reciprocal.
                let mut product: Option<usize> = None;
                let mut divisors = Vec::new();
                for factor in factors {
                    if exponent_value(factor.coefficient) == Some(-1.0) {
                        divisors.push(register(self, factor.rest));
                        continue;
                    }
                    let power = self.power(factor.coefficient, register(self, factor.rest))?;
                    product = Some(match product {
                        None => power,
                        Some(left) => {
                            let target = self.new_register();
                            self.instructions.push(Instruction::Multiply {
                                target,
                                left,
                                right: power,
                            });
                            target
                        }
                    });
                }
                for divisor in divisors {
                    let target = self.new_register();
                    self.instructions.push(match product {
                        None => Instruction::Reciprocal {
                            target,
                            operand: divisor,
                        },
                        Some(left) => Instruction::Divide {
                            target,
                            left,
                            right: divisor,
                        },
                    });
                    product = Some(target);
                }
                let coefficient = number_value(coefficient);
                match product {
                    Some(operand) if coefficient == 1.0 => operand,
                    Some(operand) => {
                        let target = self.new_register();
                        self.instructions.push(Instruction::Scale {
                            target,
                            operand,
                            factor: coefficient,
                        });
                        target
                    }
                    None => self.constant(coefficient),
                }
            }
            View::Pow { base, exponent } => self.power(exponent, register(self, base))?,
            View::Function { kind, args } => {
                let target = self.new_register();
                let unary = |function| Instruction::Unary {
                    target,
                    operand: register(self, args[0]),
                    function,
                };
                let instruction = match kind {
                    FunctionKind::Sin
                    | FunctionKind::Cos
                    | FunctionKind::Tan
                    | FunctionKind::Exp
                    | FunctionKind::Log
                    | FunctionKind::Abs
                    | FunctionKind::Sign
                    | FunctionKind::Heaviside
                    | FunctionKind::Atan
                    | FunctionKind::Sinh
                    | FunctionKind::Cosh => unary(kind),
                    FunctionKind::Atan2 => Instruction::Atan2 {
                        target,
                        y: register(self, args[0]),
                        x: register(self, args[1]),
                    },
                    FunctionKind::Dirac => {
                        return Err(NumericError::NoNumericValue {
                            expression: expression.to_plain(),
                        });
                    }
                };
                self.instructions.push(instruction);
                target
            }
        })
    }

    /// `base ^ exponent` with the base already in `base_register`.
    fn power(&mut self, exponent: Expr, base_register: usize) -> Result<usize, NumericError> {
        let target;
        let instruction = match exponent.view() {
            View::Number(Number::Exact(value)) if value.is_one() => return Ok(base_register),
            View::Number(Number::Exact(value)) if value.to_i64() == Some(2) => {
                target = self.new_register();
                Instruction::Square {
                    target,
                    operand: base_register,
                }
            }
            View::Number(Number::Exact(value)) if value.to_i64() == Some(-1) => {
                target = self.new_register();
                Instruction::Reciprocal {
                    target,
                    operand: base_register,
                }
            }
            View::Number(Number::Exact(value))
                if value.is_integer()
                    && value
                        .to_i64()
                        .is_some_and(|n| n.unsigned_abs() <= i32::MAX as u64) =>
            {
                target = self.new_register();
                Instruction::PowerInteger {
                    target,
                    base: base_register,
                    exponent: value.to_i64().unwrap_or_default() as i32,
                }
            }
            View::Number(number) => {
                let value = number_value(number);
                target = self.new_register();
                if value == 0.5 {
                    Instruction::Sqrt {
                        target,
                        operand: base_register,
                    }
                } else {
                    Instruction::PowerReal {
                        target,
                        base: base_register,
                        exponent: value,
                    }
                }
            }
            _ => {
                let exponent_register = self.register_of(exponent)?;
                target = self.new_register();
                Instruction::PowerGeneral {
                    target,
                    base: base_register,
                    exponent: exponent_register,
                }
            }
        };
        self.instructions.push(instruction);
        Ok(target)
    }
}

fn number_value(number: &Number) -> f64 {
    number.to_f64()
}

/// The value of a numeric exponent, if it is a number.
fn exponent_value(exponent: Expr) -> Option<f64> {
    match exponent.view() {
        View::Number(number) => Some(number.to_f64()),
        _ => None,
    }
}

fn number_of(expression: Expr) -> f64 {
    match expression.view() {
        View::Number(number) => number.to_f64(),
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap as Map;
    use symlab_cas::{atan, atan2, coord, cos, cosh, exp, pi, rat, sin, sinh, sqrt, sym};

    fn check(expression: Expr, inputs: &[Expr], points: &[&[f64]]) {
        let compiled = CompiledFunction::compile(&[expression], inputs).unwrap();
        for point in points {
            let values: Map<Expr, f64> =
                inputs.iter().copied().zip(point.iter().copied()).collect();
            let expected = expression.eval_f64(&values).unwrap();
            let got = compiled.eval(point).unwrap()[0];
            assert!(
                (got - expected).abs() <= 1e-12 * expected.abs().max(1.0),
                "{} at {point:?}: {got} vs {expected}",
                expression.to_plain()
            );
        }
    }

    #[test]
    fn compiled_values_agree_with_the_engine_evaluator() {
        let [x, y] = [sym("x"), sym("y")];
        let points: &[&[f64]] = &[&[0.3, -1.2], &[2.0, 0.5], &[-0.7, 3.1]];
        for expression in [
            3 * x.pow(2) * y - x / y + rat(1, 3),
            sin(x * y) + cos(x).pow(2) - exp(-x) * y.pow(3),
            sqrt(x * x + y * y) + atan2(y, x),
            (x + 1).pow(y) + x.pow(rat(3, 2)).pow(2),
            x.pow(-3) + 2.5 * y,
            atan(x * y) + pi() * x,
            sinh(x * y) - 2 * cosh(x + y),
        ] {
            check(expression, &[x, y], points);
        }
    }

    #[test]
    fn hyperbolic_functions_compile_to_their_f64_values() {
        // sinh(0.3·(−1.2)) and cosh(0.3 − 1.2) by the standard library directly.
        let [x, y] = [sym("x"), sym("y")];
        let compiled = CompiledFunction::compile(&[sinh(x * y), cosh(x + y)], &[x, y]).unwrap();
        let values = compiled.eval(&[0.3, -1.2]).unwrap();
        assert!((values[0] - (-0.36f64).sinh()).abs() < 1e-15);
        assert!((values[1] - (-0.9f64).cosh()).abs() < 1e-15);
    }

    #[test]
    fn coordinates_and_velocities_are_inputs_and_shared_subexpressions_are_computed_once() {
        let phi = coord("phi_1");
        let shared = sin(phi - 1) * phi.dot();
        let outputs = [shared + 1, shared * 2, shared.pow(2)];
        let compiled = CompiledFunction::compile(&outputs, &[phi, phi.dot()]).unwrap();
        let values = compiled.eval(&[0.4, 2.0]).unwrap();
        let expected = (0.4f64 - 1.0).sin() * 2.0;
        assert!((values[0] - (expected + 1.0)).abs() < 1e-14);
        assert!((values[1] - 2.0 * expected).abs() < 1e-14);
        assert!((values[2] - expected * expected).abs() < 1e-14);
        let sines = compiled
            .instructions
            .iter()
            .filter(|instruction| {
                matches!(
                    instruction,
                    Instruction::Unary {
                        function: FunctionKind::Sin,
                        ..
                    }
                )
            })
            .count();
        assert_eq!(
            sines, 1,
            "sin(φ₁ − 1) is computed once for all three outputs"
        );
    }

    #[test]
    fn sine_and_cosine_of_one_argument_are_one_call_and_quotients_divide() {
        let [x, y] = [sym("x"), sym("y")];
        let outputs = [sin(x - y) / (1 + cos(x - y).pow(2)), cos(x - y) / y];
        check(outputs[0], &[x, y], &[&[0.3, 1.7], &[-2.0, 0.4]]);
        check(outputs[1], &[x, y], &[&[0.3, 1.7], &[-2.0, 0.4]]);
        let compiled = CompiledFunction::compile(&outputs, &[x, y]).unwrap();
        let count = |wanted: fn(&Instruction) -> bool| {
            compiled
                .instructions
                .iter()
                .filter(|instruction| wanted(instruction))
                .count()
        };
        assert_eq!(
            count(|instruction| matches!(instruction, Instruction::SinCos { .. })),
            1
        );
        assert_eq!(
            count(|instruction| matches!(
                instruction,
                Instruction::Unary {
                    function: FunctionKind::Sin | FunctionKind::Cos,
                    ..
                }
            )),
            0
        );
        assert!(count(|instruction| matches!(instruction, Instruction::Divide { .. })) >= 2);
        assert_eq!(
            count(|instruction| matches!(instruction, Instruction::PowerInteger { .. })),
            0
        );
    }

    /// The double pendulum's accelerations by Cramer's rule, with the lab sheet's parameters
    /// (the right-hand side of the benchmark `pendulum_rhs`).
    fn pendulum_right_hand_side() -> (Vec<Expr>, Vec<Expr>) {
        let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
        let [rate_1, rate_2] = [phi_1.dot(), phi_2.dot()];
        let number = |value: f64| Expr::float(value).unwrap();
        let coupling = number(0.551 * 0.323 * 0.194);
        let m11 = number(0.0134 + 0.881 * 0.187 * 0.187 + 0.551 * 0.323 * 0.323);
        let m22 = number(0.0208 + 0.551 * 0.194 * 0.194);
        let m12 = coupling * cos(phi_2 - phi_1);
        let f1 = coupling * rate_2.pow(2) * sin(phi_2 - phi_1)
            + number(9.81 * (0.551 * 0.323 + 0.881 * 0.187)) * sin(phi_1)
            - number(0.0032) * rate_1
            + number(0.0012) * (rate_2 - rate_1);
        let f2 = -coupling * rate_1.pow(2) * sin(phi_2 - phi_1)
            + number(9.81 * 0.551 * 0.194) * sin(phi_2)
            - number(0.0012) * (rate_2 - rate_1);
        let determinant = m11 * m22 - m12 * m12;
        let outputs = vec![
            rate_1,
            rate_2,
            (f1 * m22 - m12 * f2) / determinant,
            (m11 * f2 - m12 * f1) / determinant,
        ];
        (outputs, vec![phi_1, phi_2, rate_1, rate_2])
    }

    fn random_point_config() -> proptest::test_runner::Config {
        proptest::test_runner::Config {
            cases: 256,
            rng_seed: proptest::test_runner::RngSeed::Fixed(0x5EED_0005),
            failure_persistence: None,
            ..proptest::test_runner::Config::default()
        }
    }

    proptest::proptest! {
        #![proptest_config(random_point_config())]

        /// At random states, every compiled output is within 1e-14 relative of `eval_f64` of
        /// the same expression (sums add in the engine's order, so most agree bit for bit; only
        /// products may round differently).
        #[test]
        fn compiled_pendulum_agrees_with_eval_f64_at_random_points(
            state in proptest::array::uniform4(-6.0f64..6.0)
        ) {
            let (outputs, inputs) = pendulum_right_hand_side();
            let compiled = CompiledFunction::compile(&outputs, &inputs).unwrap();
            let values: Map<Expr, f64> = inputs.iter().copied().zip(state).collect();
            let got = compiled.eval(&state).unwrap();
            for (output, value) in outputs.iter().zip(&got) {
                let expected = output.eval_f64(&values).unwrap();
                proptest::prop_assert!(
                    (value - expected).abs() <= 1e-14 * expected.abs(),
                    "{} at {state:?}: {value} vs {expected}", output.to_plain()
                );
            }
        }

        /// The same for a mix of every instruction kind, at random points where each is defined.
        #[test]
        fn compiled_mixed_expressions_agree_with_eval_f64_at_random_points(
            x in 0.1f64..4.0,
            y in -3.0f64..3.0,
        ) {
            let [a, b] = [sym("x"), sym("y")];
            let outputs = [
                3 * a.pow(2) * b - a / b.pow(2) + rat(1, 3) + 2 * sin(a) * cos(a),
                sqrt(a * a + b * b) + atan2(b, a) + exp(-a) * b.pow(3),
                (a + 1).pow(b) + a.pow(rat(3, 2)) - a.pow(-3) * b,
                symlab_cas::tan(b / 4) * symlab_cas::log(a) + symlab_cas::abs(b),
            ];
            let compiled = CompiledFunction::compile(&outputs, &[a, b]).unwrap();
            let values: Map<Expr, f64> = [(a, x), (b, y)].into_iter().collect();
            let got = compiled.eval(&[x, y]).unwrap();
            for (output, value) in outputs.iter().zip(&got) {
                let expected = output.eval_f64(&values).unwrap();
                proptest::prop_assert!(
                    (value - expected).abs() <= 1e-14 * expected.abs(),
                    "{} at ({x}, {y}): {value} vs {expected}", output.to_plain()
                );
            }
        }
    }

    #[test]
    fn the_pendulum_right_hand_side_is_short_straight_line_code() {
        let (outputs, inputs) = pendulum_right_hand_side();
        let compiled = CompiledFunction::compile(&outputs, &inputs).unwrap();
        let sums = compiled
            .instructions
            .iter()
            .filter(|instruction| matches!(instruction, Instruction::LinearCombination { .. }))
            .count();
        // The six sums (φ₂ − φ₁, the determinant, f₁ and f₂ and the two numerators, with the
        // forces expanded into them) are one instruction each, and the three sines and one
        // cosine are two sin calls and one sin_cos.
        assert_eq!(sums, 6, "{:?}", compiled.instructions);
        assert_eq!(compiled.n_instructions(), 18, "{:?}", compiled.instructions);
    }

    #[test]
    fn a_leaf_that_is_not_an_input_is_an_error_naming_it() {
        let [x, y] = [sym("x"), sym("y")];
        let error = CompiledFunction::compile(&[x + y], &[x]).unwrap_err();
        assert_eq!(
            error.to_string(),
            "compile: `y` occurs in the expressions but is not one of the inputs"
        );
        let mut evaluator_source = CompiledFunction::compile(&[x], &[x]).unwrap();
        let error = evaluator_source
            .evaluator()
            .eval_into(&[1.0, 2.0], &mut [0.0])
            .unwrap_err();
        assert!(error.to_string().contains("2 inputs"), "{error}");
        evaluator_source.n_inputs = 1;
    }
}
