//! Initial value problems ẏ = f(t, y): adaptive Dormand–Prince 5(4) for non-stiff systems and
//! the Rosenbrock method of MATLAB's `ode23s` for stiff ones, with results as time series.
//!
//! Dormand–Prince comes from the `ode_solvers` crate (Hairer, Nørsett & Wanner, *Solving
//! Ordinary Differential Equations I*, §II.5, with dense output at the requested times). The
//! stiff method is the second-order Rosenbrock(2,3) pair of L. F. Shampine and M. W. Reichelt,
//! "The MATLAB ODE Suite", SIAM J. Sci. Comput. 18 (1997), with a finite-difference Jacobian.
//!
//! **Invariant:** a [`Trajectory`] holds strictly increasing times that start at t₀ and end at
//! t₁ exactly, with one state vector per time; a failed integration is an error, never a
//! truncated trajectory.

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DMatrix, DVector, DefaultAllocator, Dim, Dyn, OVector};
use ode_solvers::System;
use ode_solvers::dopri5::Dopri5;

use crate::NumericError;

/// Which integrator to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OdeMethod {
    /// Explicit Dormand–Prince 5(4), MATLAB's `ode45`: the default for non-stiff problems.
    DormandPrince45,
    /// Linearly implicit Rosenbrock(2,3), MATLAB's `ode23s`: for stiff problems.
    Rosenbrock23,
}

/// Tolerances, method and output grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OdeOptions {
    /// The integrator.
    pub method: OdeMethod,
    /// Relative tolerance (MATLAB's default is 1e-3; ours is stricter, 1e-8).
    pub relative_tolerance: f64,
    /// Absolute tolerance.
    pub absolute_tolerance: f64,
    /// Number of equal intervals of the output grid.
    pub n_output_intervals: usize,
}

impl Default for OdeOptions {
    fn default() -> OdeOptions {
        OdeOptions {
            method: OdeMethod::DormandPrince45,
            relative_tolerance: 1e-8,
            absolute_tolerance: 1e-10,
            n_output_intervals: 500,
        }
    }
}

/// A solution as a time series.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// The times, increasing from t₀ to t₁.
    pub times: Vec<f64>,
    /// `states[k]` is the state at `times[k]`.
    pub states: Vec<Vec<f64>>,
    /// How much work the integrator did (MATLAB's `odeset('Stats', 'on')`).
    pub statistics: OdeStatistics,
}

/// The integrator's counts for one solution: the steps it kept, the steps it rejected (and
/// retried smaller) and the evaluations of the right-hand side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OdeStatistics {
    /// Steps accepted by the error control.
    pub accepted_steps: usize,
    /// Steps rejected by the error control and retried with a smaller step.
    pub rejected_steps: usize,
    /// Evaluations of the right-hand side (finite-difference Jacobians included).
    pub rhs_evaluations: usize,
}

impl Trajectory {
    /// The values of state component `index` over time (e.g. y, or ẏ).
    pub fn component(&self, index: usize) -> Vec<f64> {
        self.states
            .iter()
            .map(|state| state.get(index).copied().unwrap_or(f64::NAN))
            .collect()
    }

    /// The state at `time`, interpolated linearly between output points; `None` outside the
    /// interval.
    pub fn at(&self, time: f64) -> Option<Vec<f64>> {
        let (first, last) = (*self.times.first()?, *self.times.last()?);
        if !(first..=last).contains(&time) {
            return None;
        }
        let upper = self
            .times
            .partition_point(|sample| *sample < time)
            .min(self.times.len() - 1);
        if upper == 0 || self.times[upper] == time {
            return Some(self.states[upper].clone());
        }
        let lower = upper - 1;
        let weight = (time - self.times[lower]) / (self.times[upper] - self.times[lower]);
        Some(
            self.states[lower]
                .iter()
                .zip(&self.states[upper])
                .map(|(a, b)| a + weight * (b - a))
                .collect(),
        )
    }
}

/// MATLAB's `ode45`: Dormand–Prince with the default options.
pub fn ode45(
    rhs: impl Fn(f64, &[f64], &mut [f64]),
    interval: (f64, f64),
    initial: &[f64],
) -> Result<Trajectory, NumericError> {
    integrate_ode(rhs, interval, initial, OdeOptions::default())
}

/// MATLAB's `ode23s`: the stiff Rosenbrock method with the default tolerances.
pub fn ode23s(
    rhs: impl Fn(f64, &[f64], &mut [f64]),
    interval: (f64, f64),
    initial: &[f64],
) -> Result<Trajectory, NumericError> {
    integrate_ode(
        rhs,
        interval,
        initial,
        OdeOptions {
            method: OdeMethod::Rosenbrock23,
            relative_tolerance: 1e-6,
            absolute_tolerance: 1e-9,
            ..OdeOptions::default()
        },
    )
}

/// Integrates ẏ = rhs(t, y, ẏ) from `initial` over `interval` = (t₀, t₁), t₁ > t₀.
pub fn integrate_ode(
    rhs: impl Fn(f64, &[f64], &mut [f64]),
    interval: (f64, f64),
    initial: &[f64],
    options: OdeOptions,
) -> Result<Trajectory, NumericError> {
    let (start, end) = interval;
    if initial.is_empty() {
        return Err(NumericError::OdeProblem(
            "the initial state is empty".to_string(),
        ));
    }
    if !(start.is_finite() && end.is_finite() && end > start) {
        return Err(NumericError::OdeProblem(format!(
            "the interval ({start}, {end}) must be finite with t₁ > t₀"
        )));
    }
    if !(options.relative_tolerance > 0.0 && options.absolute_tolerance > 0.0) {
        return Err(NumericError::OdeProblem(
            "the tolerances must be positive".to_string(),
        ));
    }
    if let Some(index) = initial.iter().position(|value| !value.is_finite()) {
        return Err(NumericError::OdeProblem(format!(
            "initial state component {index} is not a finite number"
        )));
    }
    let n_intervals = options.n_output_intervals.max(1);
    match options.method {
        OdeMethod::DormandPrince45 => {
            dormand_prince(&rhs, start, end, initial, options, n_intervals)
        }
        OdeMethod::Rosenbrock23 => rosenbrock(&rhs, start, end, initial, options, n_intervals),
    }
}

struct ClosureSystem<'a, F> {
    rhs: &'a F,
}

impl<F: Fn(f64, &[f64], &mut [f64]), D: Dim> System<f64, OVector<f64, D>> for ClosureSystem<'_, F>
where
    DefaultAllocator: Allocator<D>,
{
    fn system(&self, time: f64, state: &OVector<f64, D>, derivative: &mut OVector<f64, D>) {
        (self.rhs)(time, state.as_slice(), derivative.as_mut_slice());
    }
}

/// Dormand–Prince on a state vector of compile-time size for the small systems of the book
/// (up to 12 states: the vector arithmetic of every stage then allocates nothing, which was a
/// third of the time for the double pendulum), on a heap vector otherwise. Same method, same
/// arithmetic, same results.
fn dormand_prince<F: Fn(f64, &[f64], &mut [f64])>(
    rhs: &F,
    start: f64,
    end: f64,
    initial: &[f64],
    options: OdeOptions,
    n_intervals: usize,
) -> Result<Trajectory, NumericError> {
    let arguments = (start, end, initial, options, n_intervals);
    match initial.len() {
        1 => dormand_prince_in(rhs, Const::<1>, arguments),
        2 => dormand_prince_in(rhs, Const::<2>, arguments),
        3 => dormand_prince_in(rhs, Const::<3>, arguments),
        4 => dormand_prince_in(rhs, Const::<4>, arguments),
        5 => dormand_prince_in(rhs, Const::<5>, arguments),
        6 => dormand_prince_in(rhs, Const::<6>, arguments),
        7 => dormand_prince_in(rhs, Const::<7>, arguments),
        8 => dormand_prince_in(rhs, Const::<8>, arguments),
        10 => dormand_prince_in(rhs, Const::<10>, arguments),
        12 => dormand_prince_in(rhs, Const::<12>, arguments),
        size => dormand_prince_in(rhs, Dyn(size), arguments),
    }
}

fn dormand_prince_in<F: Fn(f64, &[f64], &mut [f64]), D: Dim>(
    rhs: &F,
    dimension: D,
    (start, end, initial, options, n_intervals): (f64, f64, &[f64], OdeOptions, usize),
) -> Result<Trajectory, NumericError>
where
    DefaultAllocator: Allocator<D>,
    OVector<f64, D>: std::ops::Mul<f64, Output = OVector<f64, D>>,
{
    let step = (end - start) / n_intervals as f64;
    let system = ClosureSystem { rhs };
    let mut stepper = Dopri5::new(
        system,
        start,
        end,
        step,
        OVector::<f64, D>::from_row_slice_generic(dimension, Const::<1>, initial),
        options.relative_tolerance,
        options.absolute_tolerance,
    );
    let counts = stepper
        .integrate()
        .map_err(|error| NumericError::OdeFailed {
            time: f64::NAN,
            reason: error.to_string(),
        })?;
    let statistics = OdeStatistics {
        accepted_steps: counts.accepted_steps as usize,
        rejected_steps: counts.rejected_steps as usize,
        rhs_evaluations: counts.num_eval as usize,
    };
    let mut times = stepper.x_out().clone();
    let mut states: Vec<Vec<f64>> = stepper
        .y_out()
        .iter()
        .map(|state| state.as_slice().to_vec())
        .collect();
    // The dense output lands on the grid up to rounding; pin the end point exactly.
    if let Some(last) = times
        .last_mut()
        .filter(|last| (**last - end).abs() <= 1e-9 * (end - start))
    {
        *last = end;
    }
    dedup_times(&mut times, &mut states);
    check_finite(&times, &states)?;
    Ok(Trajectory {
        times,
        states,
        statistics,
    })
}

fn dedup_times(times: &mut Vec<f64>, states: &mut Vec<Vec<f64>>) {
    let mut keep = Vec::with_capacity(times.len());
    let mut previous = f64::NEG_INFINITY;
    for (index, time) in times.iter().enumerate() {
        if *time > previous {
            keep.push(index);
            previous = *time;
        }
    }
    *times = keep.iter().map(|index| times[*index]).collect();
    *states = keep.iter().map(|index| states[*index].clone()).collect();
}

fn check_finite(times: &[f64], states: &[Vec<f64>]) -> Result<(), NumericError> {
    for (time, state) in times.iter().zip(states) {
        if state.iter().any(|value| !value.is_finite()) {
            return Err(NumericError::OdeFailed { time: *time, reason: "the solution is no longer finite (it blows up or the right-hand side is undefined)".to_string() });
        }
    }
    Ok(())
}

/// Shampine & Reichelt's Rosenbrock(2,3) with error control on the embedded third-order
/// estimate; output at the grid points by cubic Hermite interpolation between steps.
fn rosenbrock<F: Fn(f64, &[f64], &mut [f64])>(
    rhs: &F,
    start: f64,
    end: f64,
    initial: &[f64],
    options: OdeOptions,
    n_intervals: usize,
) -> Result<Trajectory, NumericError> {
    let n = initial.len();
    let d = 1.0 / (2.0 + std::f64::consts::SQRT_2);
    let e32 = 6.0 + std::f64::consts::SQRT_2;
    let evaluate = |time: f64, state: &DVector<f64>| {
        let mut derivative = DVector::zeros(n);
        rhs(time, state.as_slice(), derivative.as_mut_slice());
        derivative
    };
    let grid: Vec<f64> = (0..=n_intervals)
        .map(|k| {
            if k == n_intervals {
                end
            } else {
                start + (end - start) * k as f64 / n_intervals as f64
            }
        })
        .collect();
    let mut times = vec![start];
    let mut states = vec![initial.to_vec()];
    let mut next_output = 1;
    let mut time = start;
    let mut state = DVector::from_row_slice(initial);
    let mut slope = evaluate(time, &state);
    let mut step = (end - start) / 100.0;
    let minimum_step = 16.0 * f64::EPSILON * (end - start).abs().max(1.0);
    let mut n_steps = 0usize;
    let mut statistics = OdeStatistics {
        rhs_evaluations: 1,
        ..OdeStatistics::default()
    };
    while time < end {
        n_steps += 1;
        if n_steps > 1_000_000 {
            return Err(NumericError::OdeFailed {
                time,
                reason: "more than a million steps; the problem may need a smaller interval"
                    .to_string(),
            });
        }
        step = step.min(end - time);
        // Jacobians by forward differences, scaled to each component.
        let mut jacobian = DMatrix::zeros(n, n);
        for column in 0..n {
            let delta = f64::EPSILON.sqrt() * state[column].abs().max(1.0);
            let mut shifted = state.clone();
            shifted[column] += delta;
            let column_values = (evaluate(time, &shifted) - &slope) / delta;
            jacobian.set_column(column, &column_values);
        }
        let time_delta = f64::EPSILON.sqrt() * time.abs().max(1.0);
        let time_derivative = (evaluate(time + time_delta, &state) - &slope) / time_delta;
        statistics.rhs_evaluations += n + 1;
        loop {
            let w = DMatrix::identity(n, n) - &jacobian * (step * d);
            let Some(lu) = Some(w.lu()).filter(|lu| lu.is_invertible()) else {
                step *= 0.5;
                if step < minimum_step {
                    return Err(NumericError::OdeFailed {
                        time,
                        reason: "the Rosenbrock matrix I − h·d·J is singular".to_string(),
                    });
                }
                continue;
            };
            let solve = |vector: DVector<f64>| {
                lu.solve(&vector)
                    .unwrap_or_else(|| DVector::from_element(n, f64::NAN))
            };
            let k1 = solve(&slope + &time_derivative * (step * d));
            let f1 = evaluate(time + 0.5 * step, &(&state + &k1 * (0.5 * step)));
            let k2 = solve(&f1 - &k1) + &k1;
            let new_state = &state + &k2 * step;
            let f2 = evaluate(time + step, &new_state);
            statistics.rhs_evaluations += 2;
            let k3 = solve(
                &f2 - (&k2 - &f1) * e32 - (&k1 - &slope) * 2.0 + &time_derivative * (step * d),
            );
            let error = (&k1 - &k2 * 2.0 + &k3) * (step / 6.0);
            let mut error_norm: f64 = 0.0;
            for index in 0..n {
                let scale = options.absolute_tolerance
                    + options.relative_tolerance * state[index].abs().max(new_state[index].abs());
                error_norm = error_norm.max((error[index] / scale).abs());
            }
            if !error_norm.is_finite() {
                statistics.rejected_steps += 1;
                step *= 0.25;
            } else if error_norm <= 1.0 {
                statistics.accepted_steps += 1;
                let new_time = if end - (time + step) <= minimum_step {
                    end
                } else {
                    time + step
                };
                while next_output < grid.len() && grid[next_output] <= new_time {
                    let output_time = grid[next_output];
                    let interpolated =
                        hermite(time, &state, &slope, new_time, &new_state, &f2, output_time);
                    times.push(output_time);
                    states.push(interpolated.as_slice().to_vec());
                    next_output += 1;
                }
                time = new_time;
                state = new_state;
                slope = f2;
                step *= (0.8 * error_norm.max(1e-10).powf(-1.0 / 3.0)).clamp(0.2, 5.0);
                break;
            } else {
                statistics.rejected_steps += 1;
                step *= (0.8 * error_norm.powf(-1.0 / 3.0)).clamp(0.1, 0.8);
            }
            if step < minimum_step {
                return Err(NumericError::OdeFailed {
                    time,
                    reason: "the step size fell below the resolution of t".to_string(),
                });
            }
        }
    }
    check_finite(&times, &states)?;
    Ok(Trajectory {
        times,
        states,
        statistics,
    })
}

/// Cubic Hermite interpolation on [t₀, t₁] from values and slopes at both ends.
fn hermite(
    t0: f64,
    y0: &DVector<f64>,
    f0: &DVector<f64>,
    t1: f64,
    y1: &DVector<f64>,
    f1: &DVector<f64>,
    time: f64,
) -> DVector<f64> {
    let h = t1 - t0;
    if h == 0.0 {
        return y1.clone();
    }
    let s = (time - t0) / h;
    let h00 = 2.0 * s * s * s - 3.0 * s * s + 1.0;
    let h10 = s * s * s - 2.0 * s * s + s;
    let h01 = -2.0 * s * s * s + 3.0 * s * s;
    let h11 = s * s * s - s * s;
    y0 * h00 + f0 * (h10 * h) + y1 * h01 + f1 * (h11 * h)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The damped oscillator ÿ + 2ζω ẏ + ω² y = 0 with y(0) = 1, ẏ(0) = 0, and its closed form
    /// y = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t), ω_d = ω√(1 − ζ²) (derived by hand).
    fn oscillator(time: f64, state: &[f64], derivative: &mut [f64]) {
        let (zeta, omega) = (0.1, 2.0);
        let _ = time;
        derivative[0] = state[1];
        derivative[1] = -2.0 * zeta * omega * state[1] - omega * omega * state[0];
    }

    fn exact(time: f64) -> f64 {
        let (zeta, omega) = (0.1f64, 2.0f64);
        let damped = omega * (1.0 - zeta * zeta).sqrt();
        (-zeta * omega * time).exp()
            * ((damped * time).cos() + zeta * omega / damped * (damped * time).sin())
    }

    #[test]
    fn dormand_prince_matches_the_closed_form_of_a_damped_oscillator() {
        let trajectory = ode45(oscillator, (0.0, 20.0), &[1.0, 0.0]).unwrap();
        assert_eq!(trajectory.times.first(), Some(&0.0));
        assert_eq!(trajectory.times.last(), Some(&20.0));
        for (time, state) in trajectory.times.iter().zip(&trajectory.states) {
            assert!(
                (state[0] - exact(*time)).abs() < 1e-7,
                "t = {time}: {} vs {}",
                state[0],
                exact(*time)
            );
        }
    }

    /// The counts are the integrator's own: the right-hand side is counted here independently,
    /// and a tighter tolerance must cost more steps and give a smaller error.
    #[test]
    fn statistics_count_the_right_hand_sides_and_grow_with_the_tolerance() {
        for method in [OdeMethod::DormandPrince45, OdeMethod::Rosenbrock23] {
            let run = |relative_tolerance: f64, absolute_tolerance: f64| {
                let calls = std::cell::Cell::new(0usize);
                let trajectory = integrate_ode(
                    |time, state, derivative| {
                        calls.set(calls.get() + 1);
                        oscillator(time, state, derivative)
                    },
                    (0.0, 10.0),
                    &[1.0, 0.0],
                    OdeOptions {
                        method,
                        relative_tolerance,
                        absolute_tolerance,
                        n_output_intervals: 50,
                    },
                )
                .unwrap();
                let error = (trajectory.states.last().unwrap()[0] - exact(10.0)).abs();
                (trajectory.statistics, calls.get(), error)
            };
            let (loose, loose_calls, loose_error) = run(1e-3, 1e-6);
            let (tight, tight_calls, tight_error) = run(1e-8, 1e-10);
            assert_eq!(loose.rhs_evaluations, loose_calls, "{method:?}");
            assert_eq!(tight.rhs_evaluations, tight_calls, "{method:?}");
            assert!(loose.accepted_steps > 0, "{method:?}");
            assert!(
                tight.accepted_steps > 2 * loose.accepted_steps,
                "{method:?}: {tight:?} against {loose:?}"
            );
            assert!(tight_error < loose_error, "{method:?}");
        }
    }

    #[test]
    fn rosenbrock_handles_a_stiff_linear_system_and_matches_its_solution() {
        // y' = -1000 (y - cos t) - sin t has the solution y = cos t for y(0) = 1; explicit
        // methods need thousands of tiny steps here.
        let stiff = |time: f64, state: &[f64], derivative: &mut [f64]| {
            derivative[0] = -1000.0 * (state[0] - time.cos()) - time.sin();
        };
        let trajectory = ode23s(stiff, (0.0, 2.0), &[1.0]).unwrap();
        for (time, state) in trajectory.times.iter().zip(&trajectory.states) {
            assert!(
                (state[0] - time.cos()).abs() < 1e-4,
                "t = {time}: {}",
                state[0]
            );
        }
        let oscillating = integrate_ode(
            oscillator,
            (0.0, 10.0),
            &[1.0, 0.0],
            OdeOptions {
                method: OdeMethod::Rosenbrock23,
                relative_tolerance: 1e-7,
                absolute_tolerance: 1e-9,
                n_output_intervals: 100,
            },
        )
        .unwrap();
        let final_state = oscillating.states.last().unwrap();
        assert!(
            (final_state[0] - exact(10.0)).abs() < 1e-3,
            "{} vs {}",
            final_state[0],
            exact(10.0)
        );
    }

    #[test]
    fn interpolation_and_components_read_the_series() {
        let trajectory = ode45(oscillator, (0.0, 1.0), &[1.0, 0.0]).unwrap();
        let y = trajectory.component(0);
        assert_eq!(y.len(), trajectory.times.len());
        let middle = trajectory.at(0.5).unwrap();
        assert!((middle[0] - exact(0.5)).abs() < 1e-5);
        assert_eq!(trajectory.at(1.5), None);
    }

    #[test]
    fn bad_problems_are_errors_that_say_what_is_wrong() {
        let error = ode45(oscillator, (1.0, 0.0), &[1.0, 0.0]).unwrap_err();
        assert!(error.to_string().contains("t₁ > t₀"), "{error}");
        let error = ode45(oscillator, (0.0, 1.0), &[]).unwrap_err();
        assert!(error.to_string().contains("empty"), "{error}");
        let blow_up =
            |_time: f64, state: &[f64], derivative: &mut [f64]| derivative[0] = state[0] * state[0];
        assert!(
            ode45(blow_up, (0.0, 2.0), &[1.0]).is_err(),
            "y' = y² from y(0) = 1 blows up at t = 1"
        );
    }
}
