#![allow(missing_docs)]
use std::time::Instant;
use symlab_poly::*;

fn c(v: i64, n: usize) -> Poly {
    Poly::constant(Rational::from(v), n)
}

fn time<T>(label: &str, f: impl Fn() -> T) -> T {
    let start = Instant::now();
    let mut out = f();
    let mut runs = 1;
    while start.elapsed().as_millis() < 300 && runs < 1000 {
        out = f();
        runs += 1;
    }
    println!(
        "{label}: {:?} per run ({runs} runs)",
        start.elapsed() / runs
    );
    out
}

fn main() {
    let n = 1;
    let x = Poly::var(0, n);
    let mut a = c(1, n);
    let mut b = c(1, n);
    let mut g = c(1, n);
    for k in 0..10 {
        g = &g * &(&x - &c(k * 3 - 7, n));
    }
    for k in 0..20 {
        a = &a * &(&x + &c(k + 11, n));
        b = &b * &(&x.pow(2) + &c(k + 2, n));
    }
    let (ga, gb) = (&a * &g, &b * &g);
    let r = time("univariate deg30 gcd", || gcd(&ga, &gb));
    assert_eq!(r, g.primitive_part());

    let n = 3;
    let (x, y, z) = (Poly::var(0, n), Poly::var(1, n), Poly::var(2, n));
    let base = (&x + &y + &z + &c(1, n)).pow(5);
    let a = &base * &(&x - &y + &c(2, n));
    let b = &base * &(&(&x * &z) + &y - &c(3, n));
    let r = time("trivariate (x+y+z+1)^5 gcd", || gcd(&a, &b));
    assert_eq!(r, base);
    let r2 = time("trivariate cofactors", || cofactors(&a, &b).1);
    assert_eq!(r2, &x - &y + &c(2, n));

    let n = 8;
    let v: Vec<Poly> = (0..n).map(|i| Poly::var(i, n)).collect();
    // mechanics-like: l1*m2*c1 + l2*m2*c2 + ...
    let s1 = &(&(&v[0] * &v[1]) * &v[2]) + &(&(&v[3] * &v[1]) * &v[4]);
    let s2 = &(&v[5] * &v[6]) - &(&v[7] * &v[0]);
    let s3 = &(&v[2] * &v[4]) + &v[6].pow(2);
    let common = &s1 * &s2;
    let a = &common * &s3;
    let b = &common * &(&s3 + &v[3]);
    let r = time("8-var sparse gcd", || gcd(&a, &b));
    assert_eq!(r, common.primitive_part());
    let coprime_a = &s1 * &s3;
    let coprime_b = &s2 * &(&s3 + &v[1]);
    let r = time("8-var sparse coprime gcd", || gcd(&coprime_a, &coprime_b));
    assert!(r.is_one());

    let n = 4;
    let w: Vec<Poly> = (0..n).map(|i| Poly::var(i, n)).collect();
    let big = (&(&w[0] + &w[1]) + &(&w[2] * &w[3]) + &c(2, n)).pow(6);
    let a = &big * &(&w[0].pow(3) - &w[3]);
    let b = &big * &(&w[1].pow(3) + &w[2]);
    let r = time("4-var deg 6 gcd", || gcd(&a, &b));
    assert_eq!(r, big.primitive_part());
    let mul = time("4-var multiply", || &big * &big);
    println!("terms in product {}", mul.n_terms());

    let n = 6;
    let w: Vec<Poly> = (0..n).map(|i| Poly::var(i, n)).collect();
    let mut sum = c(1, n);
    for v in &w {
        sum = &sum + v;
    }
    let common = &sum.pow(3) + &(&w[0] * &w[5]);
    let a = &common * &(&sum.pow(2) - &w[2]);
    let b = &common * &(&(&w[1] * &w[3]).pow(2) + &w[4]);
    println!("6-var terms {} {}", a.n_terms(), b.n_terms());
    let r = time("6-var deg 5/7 gcd", || gcd(&a, &b));
    assert_eq!(r, common.primitive_part());

    let n = 2;
    let (x, y) = (Poly::var(0, n), Poly::var(1, n));
    let p = (&x.pow(2) - &y.pow(2)).pow(3) * (&x + &c(1, n)).pow(2) * (&(&x * &y) + &c(1, n));
    let f = time("factor bivariate", || factor(&p));
    println!("{}", f.to_string_with_names(&["x", "y"]));
    let n = 1;
    let x = Poly::var(0, n);
    let p = &(&x.pow(12) - &c(1, n)) * &(&x.pow(2) * &c(6, n) - &c(5, n));
    let f = time("factor x^12-1 times", || factor(&p));
    println!("{}", f.to_string_with_names(&["x"]));
    let res = time("resultant deg 6/5", || {
        (&x.pow(6) + &x + &c(3, n)).resultant(&(&x.pow(5) - &x.pow(2) * &c(7, n) + &c(1, n)), 0)
    });
    println!("res {}", res);
}
