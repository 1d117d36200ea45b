//! The n-link pendulum on a cart (n = 1…4) against an independent derivation by
//! sympy.physics.mechanics (`reference/pendulum_on_cart.py`, output stored in
//! `reference/pendulum_on_cart.txt`): M(q), f(q, q̇, u) and q̈ compared at the stored seeded
//! random states and parameter values.

use std::collections::HashMap;

use symlab_cas::{Expr, coord, sym};
use symlab_mechanics::{CartDrive, JointFriction, LinkModel, PendulumConfig, pendulum_on_cart};

const REFERENCE: &str = include_str!("../reference/pendulum_on_cart.txt");
const TOLERANCE: f64 = 1e-9;

/// One stored case: the values of every symbol and state, and SymPy's numbers.
struct ReferenceCase {
    n_links: usize,
    index: usize,
    values: HashMap<Expr, f64>,
    mass: Vec<(usize, usize, f64)>,
    forcing: Vec<(usize, f64)>,
    accelerations: Vec<f64>,
}

fn parse_reference() -> Vec<ReferenceCase> {
    let mut cases = Vec::new();
    let mut current: Option<ReferenceCase> = None;
    for line in REFERENCE.lines().filter(|line| !line.starts_with('#')) {
        let words: Vec<&str> = line.split_whitespace().collect();
        let number = |word: &str| word.parse::<f64>().expect("a number in the reference file");
        let index = |word: &str| {
            word.parse::<usize>()
                .expect("an index in the reference file")
        };
        match words.as_slice() {
            ["case", n, i] => {
                current = Some(ReferenceCase {
                    n_links: index(n.trim_start_matches("n=")),
                    index: index(i.trim_start_matches("index=")),
                    values: HashMap::new(),
                    mass: Vec::new(),
                    forcing: Vec::new(),
                    accelerations: Vec::new(),
                });
            }
            ["value", name, value] => {
                let case = current.as_mut().expect("a value inside a case");
                let key = match name.strip_prefix("dot:") {
                    Some(coordinate) => coord(coordinate).dot(),
                    None if *name == "y" || name.starts_with("phi_") => coord(name),
                    None => sym(name),
                };
                case.values.insert(key, number(value));
            }
            ["mass", row, col, value] => current
                .as_mut()
                .expect("a mass entry inside a case")
                .mass
                .push((index(row), index(col), number(value))),
            ["forcing", row, value] => current
                .as_mut()
                .expect("a forcing entry inside a case")
                .forcing
                .push((index(row), number(value))),
            ["ddot", _, value] => current
                .as_mut()
                .expect("an acceleration inside a case")
                .accelerations
                .push(number(value)),
            ["end"] => cases.extend(current.take()),
            _ => panic!("unexpected line in the reference file: {line}"),
        }
    }
    cases
}

fn close(ours: f64, reference: f64) -> bool {
    (ours - reference).abs() <= TOLERANCE * reference.abs().max(1.0)
}

#[test]
fn pendulum_on_cart_matches_sympy_mechanics_for_one_to_four_links() {
    let cases = parse_reference();
    assert_eq!(cases.len(), 12, "3 states for each of n = 1…4");
    for n_links in 1..=4 {
        let config = PendulumConfig {
            n_links,
            link_model: LinkModel::General,
            cart_drive: CartDrive::Force,
            joint_friction: JointFriction::RelativeRates,
        };
        let pendulum = pendulum_on_cart(&config).unwrap();
        let state_space = pendulum.model.state_space().unwrap();
        let mass = state_space.mass_matrix();
        assert_eq!(mass, &mass.transpose(), "n = {n_links}: M(q) is symmetric");
        for case in cases.iter().filter(|case| case.n_links == n_links) {
            let label = format!("n = {n_links}, state {}", case.index);
            assert_eq!(
                case.mass.len(),
                (n_links + 1).pow(2),
                "{label}: all of M stored"
            );
            for &(row, col, reference) in &case.mass {
                let ours = state_space.mass_matrix()[(row, col)]
                    .eval_f64(&case.values)
                    .unwrap();
                assert!(
                    close(ours, reference),
                    "{label}: M[{row},{col}] = {ours}, SymPy {reference}"
                );
            }
            for &(row, reference) in &case.forcing {
                let ours = state_space.remaining_terms()[(row, 0)]
                    .eval_f64(&case.values)
                    .unwrap();
                assert!(
                    close(ours, reference),
                    "{label}: f[{row}] = {ours}, SymPy {reference}"
                );
            }
            let rhs = state_space.eval_rhs(&case.values).unwrap();
            let n = n_links + 1;
            for (row, &reference) in case.accelerations.iter().enumerate() {
                let ours = rhs[n + row];
                assert!(
                    close(ours, reference),
                    "{label}: q̈[{row}] = {ours}, SymPy {reference}"
                );
            }
        }
    }
}
