//! Time responses (`step`, `impulse`) and frequency responses (`bode`) of linear models.
//!
//! **Invariant:** the time responses are exact on their grid up to rounding. On a grid of
//! step h the state advances by x ← Φ·x + Γ·u with Φ = e^{Ah} and Γ = ∫₀ʰ e^{Aτ} dτ · B, both
//! read off one matrix exponential of [[A, B], [0, 0]]·h (Van Loan, "Computing integrals
//! involving the matrix exponential", IEEE TAC 23, 1978), which is exact for an input that is
//! constant between grid points, as a unit step is. Nothing is integrated adaptively, so a
//! singular A (an integrator) or an unstable one needs no special case.

use symlab_numeric::{Complex, DMatrix};
use symlab_plot::{BodePlot, LinePlot};

use super::{ControlError, ControlModel, channel_name, numeric_system};

/// How many grid points a time response has (like MATLAB, enough for a smooth curve).
const TIME_SAMPLES: usize = 501;

/// How many frequencies a Bode diagram has, equally spaced on the logarithmic axis.
const FREQUENCY_SAMPLES: usize = 400;

/// Which input a time response answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ResponseKind {
    /// A unit step at t = 0, the state at rest before.
    Step,
    /// A unit impulse at t = 0: the state jumps to the input's column of B (the direct
    /// feedthrough D·δ(t) is not drawn, as in MATLAB).
    Impulse,
}

/// The response of every output to a unit step or impulse at every input, one input at a
/// time (MATLAB's `[y, t] = step(sys, tFinal)`).
#[derive(Debug, Clone, PartialEq)]
pub struct TimeResponse {
    /// The kind of input.
    pub kind: ResponseKind,
    /// The grid, equally spaced from 0.
    pub times: Vec<f64>,
    n_outputs: usize,
    n_inputs: usize,
    /// Row-major by (output, input): the output's values on the grid.
    values: Vec<Vec<f64>>,
}

/// The unit step response of `model` on [0, `final_time`], from rest.
///
/// ```
/// use symlab::prelude::*;
/// // A first-order lag ẋ = −x + u, y = x: y(t) = 1 − e^{−t}.
/// let model = ss(matrix![[-1]], matrix![[1]], matrix![[1]], matrix![[0]]).unwrap();
/// let response = step(&model, 5.0).unwrap();
/// for (time, value) in response.times.iter().zip(response.output(0, 0).unwrap()) {
///     assert!((value - (1.0 - (-time).exp())).abs() < 1e-12);
/// }
/// ```
pub fn step(model: &impl ControlModel, final_time: f64) -> Result<TimeResponse, ControlError> {
    time_response(model, final_time, ResponseKind::Step)
}

/// The unit impulse response of `model` on [0, `final_time`].
///
/// ```
/// use symlab::prelude::*;
/// // ẍ = −4x + u, y = x: y(t) = sin(2t)/2.
/// let model = ss(matrix![[0, 1], [-4, 0]], Matrix::column([0, 1]), Matrix::row([1, 0]),
///     Matrix::zeros(1, 1)).unwrap();
/// let response = impulse(&model, 10.0).unwrap();
/// for (time, value) in response.times.iter().zip(response.output(0, 0).unwrap()) {
///     assert!((value - (2.0 * time).sin() / 2.0).abs() < 1e-12);
/// }
/// ```
pub fn impulse(model: &impl ControlModel, final_time: f64) -> Result<TimeResponse, ControlError> {
    time_response(model, final_time, ResponseKind::Impulse)
}

fn time_response(
    model: &impl ControlModel,
    final_time: f64,
    kind: ResponseKind,
) -> Result<TimeResponse, ControlError> {
    let operation = match kind {
        ResponseKind::Step => "step",
        ResponseKind::Impulse => "impulse",
    };
    if !(final_time.is_finite() && final_time > 0.0) {
        return Err(ControlError::BadRange {
            operation,
            low: 0.0,
            high: final_time,
        });
    }
    let model = model.state_space()?;
    let (a, b, c, d) = numeric_system(&model, operation)?.into_matrices();
    let (n, m, p) = (a.nrows(), b.ncols(), c.nrows());
    let h = final_time / (TIME_SAMPLES - 1) as f64;
    // exp([[A, B], [0, 0]]·h) = [[Φ, Γ], [0, I]].
    let mut augmented = DMatrix::<f64>::zeros(n + m, n + m);
    augmented.view_mut((0, 0), (n, n)).copy_from(&(&a * h));
    augmented.view_mut((0, n), (n, m)).copy_from(&(&b * h));
    let exponential = augmented.exp();
    let transition = exponential.view((0, 0), (n, n)).clone_owned();
    let input_gain = exponential.view((0, n), (n, m)).clone_owned();
    let times: Vec<f64> = (0..TIME_SAMPLES).map(|index| index as f64 * h).collect();
    let mut values = vec![Vec::with_capacity(TIME_SAMPLES); p * m];
    for input in 0..m {
        let (mut state, forcing) = match kind {
            ResponseKind::Step => (
                DMatrix::<f64>::zeros(n, 1),
                DMatrix::from_column_slice(n, 1, input_gain.column(input).as_slice()),
            ),
            ResponseKind::Impulse => (
                DMatrix::from_column_slice(n, 1, b.column(input).as_slice()),
                DMatrix::<f64>::zeros(n, 1),
            ),
        };
        for _ in 0..TIME_SAMPLES {
            let output = &c * &state;
            for row in 0..p {
                let direct = match kind {
                    ResponseKind::Step => d[(row, input)],
                    ResponseKind::Impulse => 0.0,
                };
                values[row * m + input].push(output[(row, 0)] + direct);
            }
            state = &transition * &state + &forcing;
        }
    }
    Ok(TimeResponse {
        kind,
        times,
        n_outputs: p,
        n_inputs: m,
        values,
    })
}

impl TimeResponse {
    /// The values of `output` answering the unit input at `input` (both counting from 0), on
    /// [`times`](TimeResponse::times).
    pub fn output(&self, output: usize, input: usize) -> Result<&[f64], ControlError> {
        if output >= self.n_outputs || input >= self.n_inputs {
            return Err(ControlError::NoSuchChannel {
                operation: self.operation(),
                output,
                input,
                n_outputs: self.n_outputs,
                n_inputs: self.n_inputs,
            });
        }
        Ok(&self.values[output * self.n_inputs + input])
    }

    /// Every channel over time, one line each, named "u₁ → y₁" (a model with one input and
    /// one output has one unnamed line); the time axis in s.
    pub fn plot(&self) -> LinePlot {
        let title = match self.kind {
            ResponseKind::Step => "Step response",
            ResponseKind::Impulse => "Impulse response",
        };
        let mut plot = LinePlot::new()
            .title(title)
            .x_label("time t in s")
            .y_label("output y");
        let single = self.n_outputs == 1 && self.n_inputs == 1;
        for output in 0..self.n_outputs {
            for input in 0..self.n_inputs {
                let name = if single {
                    String::new()
                } else {
                    channel_name(output, input)
                };
                plot = plot.line(
                    name,
                    &self.times,
                    &self.values[output * self.n_inputs + input],
                );
            }
        }
        plot
    }

    fn operation(&self) -> &'static str {
        match self.kind {
            ResponseKind::Step => "step",
            ResponseKind::Impulse => "impulse",
        }
    }
}

/// Magnitude and phase of every channel of G(jω) over a logarithmic grid of frequencies
/// (MATLAB's `[mag, phase, wout] = bode(sys, {wmin, wmax})`, magnitude in dB).
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// The frequencies ω in rad/s.
    pub frequencies: Vec<f64>,
    n_outputs: usize,
    n_inputs: usize,
    magnitude_db: Vec<Vec<f64>>,
    phase_degrees: Vec<Vec<f64>>,
}

/// The frequency response of `model` from `low` to `high` rad/s: G(jω) = C (jωI − A)⁻¹ B + D
/// by one complex LU solve per frequency; the phase is unwrapped along the frequencies,
/// starting in (−180°, 180°] at the lowest one.
///
/// ```
/// use symlab::prelude::*;
/// // The lag 1/(s + 1): −3.01 dB and −45° at ω = 1 rad/s.
/// let model = ss(matrix![[-1]], matrix![[1]], matrix![[1]], matrix![[0]]).unwrap();
/// let diagram = bode(&model, (1.0, 100.0)).unwrap();
/// assert!((diagram.magnitude_db(0, 0).unwrap()[0] + 3.0103).abs() < 1e-4);
/// assert!((diagram.phase_degrees(0, 0).unwrap()[0] + 45.0).abs() < 1e-9);
/// ```
pub fn bode(
    model: &impl ControlModel,
    (low, high): (f64, f64),
) -> Result<FrequencyResponse, ControlError> {
    if !(low.is_finite() && high.is_finite() && low > 0.0 && low < high) {
        return Err(ControlError::BadRange {
            operation: "bode",
            low,
            high,
        });
    }
    let model = model.state_space()?;
    let (a, b, c, d) = numeric_system(&model, "bode")?.into_matrices();
    let (n, m, p) = (a.nrows(), b.ncols(), c.nrows());
    let complex = |matrix: &DMatrix<f64>| matrix.map(|value| Complex::new(value, 0.0));
    let (a, b, c) = (complex(&a), complex(&b), complex(&c));
    let ratio = (high / low).ln();
    let frequencies: Vec<f64> = (0..FREQUENCY_SAMPLES)
        .map(|index| low * (ratio * index as f64 / (FREQUENCY_SAMPLES - 1) as f64).exp())
        .collect();
    let mut magnitude_db = vec![Vec::with_capacity(FREQUENCY_SAMPLES); p * m];
    let mut phase_degrees: Vec<Vec<f64>> = vec![Vec::with_capacity(FREQUENCY_SAMPLES); p * m];
    let scale = a.iter().fold(1.0_f64, |max, value| max.max(value.norm()));
    for &frequency in &frequencies {
        let resolvent = DMatrix::from_fn(n, n, |row, col| {
            let diagonal = if row == col {
                Complex::new(0.0, frequency)
            } else {
                Complex::new(0.0, 0.0)
            };
            diagonal - a[(row, col)]
        });
        let lu = resolvent.lu();
        let smallest_pivot = lu
            .u()
            .diagonal()
            .iter()
            .fold(f64::INFINITY, |min, value| min.min(value.norm()));
        let solved = match lu.solve(&b) {
            Some(solved) if n == 0 || smallest_pivot > 1e-12 * scale => solved,
            _ => return Err(ControlError::PoleOnFrequencyAxis { frequency }),
        };
        let response = &c * solved;
        for output in 0..p {
            for input in 0..m {
                let value = response[(output, input)] + d[(output, input)];
                let index = output * m + input;
                magnitude_db[index].push(20.0 * value.norm().log10());
                let wrapped = value.im.atan2(value.re).to_degrees();
                let phase = match phase_degrees[index].last() {
                    Some(&previous) => previous + wrap_degrees(wrapped - previous),
                    None => wrapped,
                };
                phase_degrees[index].push(phase);
            }
        }
    }
    Ok(FrequencyResponse {
        frequencies,
        n_outputs: p,
        n_inputs: m,
        magnitude_db,
        phase_degrees,
    })
}

/// An angle difference brought into (−180°, 180°].
fn wrap_degrees(difference: f64) -> f64 {
    let wrapped = (difference + 180.0).rem_euclid(360.0) - 180.0;
    if wrapped == -180.0 { 180.0 } else { wrapped }
}

impl FrequencyResponse {
    /// The magnitude of a channel in dB, 20·log₁₀|G(jω)|.
    pub fn magnitude_db(&self, output: usize, input: usize) -> Result<&[f64], ControlError> {
        Ok(&self.magnitude_db[self.index(output, input)?])
    }

    /// The phase of a channel in degrees, unwrapped.
    pub fn phase_degrees(&self, output: usize, input: usize) -> Result<&[f64], ControlError> {
        Ok(&self.phase_degrees[self.index(output, input)?])
    }

    /// The Bode diagram of every channel (named "u₁ → y₁" if there are several).
    pub fn plot(&self) -> BodePlot {
        let mut plot = BodePlot::new(&self.frequencies).title("Bode diagram");
        let single = self.n_outputs == 1 && self.n_inputs == 1;
        for output in 0..self.n_outputs {
            for input in 0..self.n_inputs {
                let index = output * self.n_inputs + input;
                let name = if single {
                    String::new()
                } else {
                    channel_name(output, input)
                };
                plot = plot.response(name, &self.magnitude_db[index], &self.phase_degrees[index]);
            }
        }
        plot
    }

    fn index(&self, output: usize, input: usize) -> Result<usize, ControlError> {
        if output < self.n_outputs && input < self.n_inputs {
            Ok(output * self.n_inputs + input)
        } else {
            Err(ControlError::NoSuchChannel {
                operation: "bode",
                output,
                input,
                n_outputs: self.n_outputs,
                n_inputs: self.n_inputs,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{Matrix, StateSpace, matrix};

    fn oscillator() -> StateSpace {
        // ÿ + 0.4ẏ + 4y = 4u, y = x₁: ω₀ = 2 rad/s, ζ = 0.1, static gain 1.
        StateSpace::new(
            matrix![[0, 1], [-4, symlab_cas::rat(-2, 5)]],
            Matrix::column([0, 4]),
            Matrix::row([1, 0]),
            Matrix::zeros(1, 1),
        )
        .unwrap()
    }

    #[test]
    fn the_step_response_of_an_underdamped_oscillator_matches_the_formula() {
        // y(t) = 1 − e^{−ζω₀t}(cos ω_d t + ζω₀/ω_d · sin ω_d t) with ω_d = ω₀√(1 − ζ²).
        let (zeta, natural) = (0.1_f64, 2.0_f64);
        let damped = natural * (1.0 - zeta * zeta).sqrt();
        let response = step(&oscillator(), 20.0).unwrap();
        for (&time, &value) in response.times.iter().zip(response.output(0, 0).unwrap()) {
            let decay = (-zeta * natural * time).exp();
            let exact = 1.0
                - decay * ((damped * time).cos() + zeta * natural / damped * (damped * time).sin());
            assert!(
                (value - exact).abs() < 1e-11,
                "t = {time}: {value} vs {exact}"
            );
        }
    }

    #[test]
    fn an_integrator_and_an_unstable_pole_need_no_special_case() {
        // ẋ₁ = u (step: t), ẋ₂ = x₂ + u (step: eᵗ − 1), y = x.
        let model = StateSpace::new(
            matrix![[0, 0], [0, 1]],
            Matrix::column([1, 1]),
            Matrix::identity(2),
            Matrix::zeros(2, 1),
        )
        .unwrap();
        let response = step(&model, 3.0).unwrap();
        let (ramp, growth) = (
            response.output(0, 0).unwrap(),
            response.output(1, 0).unwrap(),
        );
        for (index, &time) in response.times.iter().enumerate() {
            assert!((ramp[index] - time).abs() < 1e-12);
            assert!((growth[index] - time.exp_m1()).abs() < 1e-10 * time.exp());
        }
        let impulse = impulse(&model, 3.0).unwrap();
        assert!((impulse.output(1, 0).unwrap()[500] - 3f64.exp()).abs() < 1e-9);
        assert!(matches!(
            response.output(2, 0),
            Err(ControlError::NoSuchChannel { .. })
        ));
    }

    #[test]
    fn a_numeric_linear_system_answers_with_its_whole_state() {
        // The oscillator as a LinearSystem: its outputs are x₁ = y and x₂ = ẏ; the step
        // response of x₂ is the derivative of y's, by hand
        // ẏ(t) = e^{−ζω₀t}·(ω₀²/ω_d)·sin ω_d t (the impulse response of 4/(s² + 0.4s + 4)).
        let system = symlab_numeric::LinearSystem::new(
            &matrix![[0, 1], [-4, symlab_cas::rat(-2, 5)]],
            &Matrix::column([0, 4]),
        )
        .unwrap();
        let response = step(&system, 10.0).unwrap();
        let (zeta, natural) = (0.1_f64, 2.0_f64);
        let damped = natural * (1.0 - zeta * zeta).sqrt();
        for (&time, &rate) in response.times.iter().zip(response.output(1, 0).unwrap()) {
            let exact =
                (-zeta * natural * time).exp() * natural * natural / damped * (damped * time).sin();
            assert!((rate - exact).abs() < 1e-11, "t = {time}");
        }
        let as_state_space = oscillator();
        let from_model = step(&as_state_space, 10.0).unwrap();
        assert_eq!(
            response.output(0, 0).unwrap(),
            from_model.output(0, 0).unwrap()
        );
    }

    #[test]
    fn the_bode_diagram_of_the_oscillator_has_its_resonance_peak() {
        // |G(jω)| = 4/√((4 − ω²)² + 0.16ω²); at ω = 2: 4/0.8 = 5, i.e. 13.98 dB, phase −90°.
        let diagram = bode(&oscillator(), (0.01, 100.0)).unwrap();
        let magnitudes = diagram.magnitude_db(0, 0).unwrap();
        let phases = diagram.phase_degrees(0, 0).unwrap();
        for (index, &omega) in diagram.frequencies.iter().enumerate() {
            let real = 4.0 - omega * omega;
            let imaginary = 0.4 * omega;
            let exact_db = 20.0 * (4.0 / real.hypot(imaginary)).log10();
            let exact_phase = -imaginary.atan2(real).to_degrees();
            assert!((magnitudes[index] - exact_db).abs() < 1e-9, "ω = {omega}");
            assert!((phases[index] - exact_phase).abs() < 1e-9, "ω = {omega}");
        }
        assert!((diagram.frequencies[399] - 100.0).abs() < 1e-9);
    }

    #[test]
    fn a_pole_on_the_frequency_axis_and_bad_ranges_are_errors() {
        let model = StateSpace::new(
            matrix![[0, 1], [-1, 0]],
            Matrix::column([0, 1]),
            Matrix::row([1, 0]),
            Matrix::zeros(1, 1),
        )
        .unwrap();
        // The poles ±j sit on the axis; a range starting at ω = 1 evaluates G there.
        assert!(matches!(
            bode(&model, (1.0, 10.0)),
            Err(ControlError::PoleOnFrequencyAxis { .. })
        ));
        assert!(matches!(
            bode(&model, (0.0, 10.0)),
            Err(ControlError::BadRange { .. })
        ));
        assert!(matches!(
            step(&model, -1.0),
            Err(ControlError::BadRange { .. })
        ));
        assert_eq!(wrap_degrees(190.0), -170.0);
        assert_eq!(wrap_degrees(-180.0), 180.0);
    }
}
