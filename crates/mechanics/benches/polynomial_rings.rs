//! Benchmark: the equations of motion of the n-link pendulum on a cart (`M` and `f`, already
//! in the trig normal form) read into each of the engine's two polynomial representations —
//! the trig polynomials of a `TrigKernelTable` (sparse monomials, hashed) and the rational
//! functions of a `KernelRing` (`symlab_poly::Poly`, one exponent per ring variable in every
//! term, sorted). It measures why mechanics runs on the first
//! (`docs/decisions/two-polynomial-rings.md`).
//!
//! `cargo bench -p symlab-mechanics --bench polynomial_rings`

use std::hint::black_box;

use symlab_cas::{Expr, KernelRing, TrigKernelTable};
use symlab_mechanics::{CartDrive, JointFriction, LinkModel, PendulumConfig, pendulum_on_cart};

fn main() {
    divan::main();
}

/// The entries of `M` and `f` of the n-link model (the configuration of the `nlink` bench).
fn entries(n_links: usize) -> Vec<Expr> {
    let pendulum = pendulum_on_cart(&PendulumConfig {
        n_links,
        link_model: LinkModel::General,
        cart_drive: CartDrive::Force,
        joint_friction: JointFriction::RelativeRates,
    })
    .expect("the generator accepts n ≥ 1");
    let motion = pendulum
        .model
        .equations_of_motion()
        .expect("the pendulum's equations derive");
    let mut entries = Vec::new();
    for matrix in [&motion.mass_matrix, &motion.remaining_terms] {
        for row in 0..matrix.n_rows() {
            for col in 0..matrix.n_cols() {
                entries.push(matrix.get(row, col).expect("an entry inside the shape"));
            }
        }
    }
    entries
}

#[divan::bench(args = [4, 8, 12], sample_count = 5, sample_size = 1)]
fn trig_polynomials(bencher: divan::Bencher, n_links: usize) {
    let entries = entries(n_links);
    bencher.bench_local(|| {
        let mut table = TrigKernelTable::new();
        for &entry in &entries {
            black_box(table.polynomial_of(entry).expect("a trig polynomial"));
        }
    });
}

#[divan::bench(args = [4, 8, 12], sample_count = 5, sample_size = 1)]
fn kernel_ring(bencher: divan::Bencher, n_links: usize) {
    let entries = entries(n_links);
    bencher.bench_local(|| black_box(KernelRing::from_exprs(&entries).expect("a ring")));
}
