//! Adaptive Gauss–Kronrod quadrature (7-point Gauss, 15-point Kronrod) of a pair of real
//! integrands over finite intervals and half-lines, the numeric side of the `fourier` check.
//!
//! A half-line [a, ∞) is mapped to [0, 1) by t = a + x/(1 − x) (and (−∞, b] by
//! t = b − x/(1 − x)); the Kronrod nodes never touch the ends, so an integrand that decays is
//! never evaluated at infinity. Intervals are bisected until the Kronrod and Gauss estimates
//! agree to the tolerance (Piessens et al., *QUADPACK*, 1983, §2.2).
//!
//! **Invariant:** a result is returned only when every interval met its tolerance within the
//! evaluation budget; otherwise the caller gets an error, never an unconverged number.

/// The Kronrod nodes in [0, 1] of the 15-point rule (the odd ones are the Gauss nodes).
const KRONROD_NODES: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];

/// The Kronrod weights, node by node.
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_728,
];

/// The 7-point Gauss weights of the nodes 1, 3, 5 and 7 of [`KRONROD_NODES`].
const GAUSS_WEIGHTS: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// How many integrand evaluations one integral may use.
const MAX_EVALUATIONS: usize = 400_000;

/// The deepest bisection.
const MAX_DEPTH: u32 = 48;

/// Which part of the line an integral covers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Interval {
    /// [a, b].
    Finite(f64, f64),
    /// [a, ∞).
    Above(f64),
    /// (−∞, b].
    Below(f64),
}

/// The integral of the two integrands `f(t) = [f₀(t), f₁(t)]` over `interval` to the absolute
/// tolerance `tolerance`, or why none could be given.
pub(crate) fn integrate_pair(
    f: &mut dyn FnMut(f64) -> Result<[f64; 2], String>,
    interval: Interval,
    tolerance: f64,
) -> Result<[f64; 2], String> {
    let mut evaluations = 0usize;
    let mut mapped = |x: f64| -> Result<[f64; 2], String> {
        let (t, jacobian) = match interval {
            Interval::Finite(..) => (x, 1.0),
            Interval::Above(a) => (a + x / (1.0 - x), 1.0 / ((1.0 - x) * (1.0 - x))),
            Interval::Below(b) => (b - x / (1.0 - x), 1.0 / ((1.0 - x) * (1.0 - x))),
        };
        let [first, second] = f(t)?;
        Ok([first * jacobian, second * jacobian])
    };
    let (low, high) = match interval {
        Interval::Finite(a, b) => (a, b),
        Interval::Above(_) | Interval::Below(_) => (0.0, 1.0),
    };
    adapt(&mut mapped, low, high, tolerance, 0, &mut evaluations)
}

/// One bisection level of [`integrate_pair`].
fn adapt(
    f: &mut dyn FnMut(f64) -> Result<[f64; 2], String>,
    low: f64,
    high: f64,
    tolerance: f64,
    depth: u32,
    evaluations: &mut usize,
) -> Result<[f64; 2], String> {
    let (kronrod, gauss) = rule(f, low, high)?;
    *evaluations += 15;
    let error = (kronrod[0] - gauss[0])
        .abs()
        .max((kronrod[1] - gauss[1]).abs());
    if error <= tolerance {
        return Ok(kronrod);
    }
    if depth >= MAX_DEPTH || *evaluations >= MAX_EVALUATIONS {
        return Err(format!(
            "the quadrature did not converge on [{low}, {high}] (error estimate {error:e})"
        ));
    }
    let middle = 0.5 * (low + high);
    let left = adapt(f, low, middle, tolerance / 2.0, depth + 1, evaluations)?;
    let right = adapt(f, middle, high, tolerance / 2.0, depth + 1, evaluations)?;
    Ok([left[0] + right[0], left[1] + right[1]])
}

/// The Kronrod and Gauss estimates on [low, high].
type Estimates = ([f64; 2], [f64; 2]);

fn rule(
    f: &mut dyn FnMut(f64) -> Result<[f64; 2], String>,
    low: f64,
    high: f64,
) -> Result<Estimates, String> {
    let centre = 0.5 * (low + high);
    let half = 0.5 * (high - low);
    let mut kronrod = [0.0; 2];
    let mut gauss = [0.0; 2];
    for (index, node) in KRONROD_NODES.iter().enumerate() {
        let points: &[f64] = if *node == 0.0 {
            &[centre]
        } else {
            &[centre - half * node, centre + half * node]
        };
        for point in points {
            let value = f(*point)?;
            for part in 0..2 {
                kronrod[part] += KRONROD_WEIGHTS[index] * value[part];
                if index % 2 == 1 {
                    gauss[part] += GAUSS_WEIGHTS[index / 2] * value[part];
                }
            }
        }
    }
    Ok((
        [kronrod[0] * half, kronrod[1] * half],
        [gauss[0] * half, gauss[1] * half],
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_integrals() {
        // ∫₀^∞ e^{−t} cos t dt = 1/2 and ∫₀^∞ e^{−t} sin t dt = 1/2.
        let mut damped = |t: f64| Ok([(-t).exp() * t.cos(), (-t).exp() * t.sin()]);
        let [cosine, sine] = integrate_pair(&mut damped, Interval::Above(0.0), 1e-12).unwrap();
        assert!((cosine - 0.5).abs() < 1e-10 && (sine - 0.5).abs() < 1e-10);
        // ∫_{−∞}^0 e^{−t²} dt = √π/2, and ∫₀^π sin t dt = 2.
        let mut gaussian = |t: f64| Ok([(-t * t).exp(), 0.0]);
        let [half_gaussian, _] =
            integrate_pair(&mut gaussian, Interval::Below(0.0), 1e-12).unwrap();
        assert!((half_gaussian - std::f64::consts::PI.sqrt() / 2.0).abs() < 1e-10);
        let mut sine = |t: f64| Ok([t.sin(), 0.0]);
        let [arch, _] = integrate_pair(
            &mut sine,
            Interval::Finite(0.0, std::f64::consts::PI),
            1e-12,
        )
        .unwrap();
        assert!((arch - 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_divergent_integral_is_an_error() {
        let mut growing = |t: f64| Ok([t, 0.0]);
        assert!(integrate_pair(&mut growing, Interval::Above(0.0), 1e-10).is_err());
    }
}
