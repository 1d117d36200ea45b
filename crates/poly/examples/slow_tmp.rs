#![allow(missing_docs)]
use std::time::Instant;
use symlab_poly::*;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self, m: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) % m
    }
}

fn random_poly(rng: &mut Lcg, terms: usize, deg: u64, n: usize) -> Poly {
    let t = rng.next(terms as u64 + 1) as usize;
    Poly::from_terms(
        n,
        (0..t)
            .map(|_| {
                (
                    (0..n).map(|_| rng.next(deg + 1) as u32).collect(),
                    Rational::new(rng.next(19) as i64 - 9, rng.next(4) as i64 + 1).unwrap(),
                )
            })
            .collect(),
    )
}

fn main() {
    let mut rng = Lcg(12345);
    let mut worst = vec![];
    let (mut tg, mut tf) = (0.0, 0.0);
    for iteration in 0..300 {
        eprint!("{iteration} ");
        let a = random_poly(&mut rng, 6, 2, 8);
        let b = random_poly(&mut rng, 6, 2, 8);
        let c = random_poly(&mut rng, 5, 2, 8);
        let (ac, bc) = (&a * &c, &b * &c);
        let t = Instant::now();
        let _ = cofactors(&ac, &bc);
        let g = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let _ = factor(&ac);
        let f = t.elapsed().as_secs_f64();
        tg += g;
        tf += f;
        worst.push((g.max(f), g, f, a, b, c));
    }
    println!("total gcd {tg:.3}s factor {tf:.3}s");
    worst.sort_by(|x, y| y.0.partial_cmp(&x.0).unwrap());
    for (_, g, f, a, b, c) in worst.iter().take(4) {
        println!("gcd {g:.4} factor {f:.4}\n a={a}\n b={b}\n c={c}");
    }
}
