//! The example on the crate's front page: exact numbers, polynomial
//! arithmetic, cancelling a rational function with `cofactors`, and
//! factorisation. It runs as a doctest of the crate documentation.

use symlab_poly::{Poly, Rational, cofactors, factor, gcd, rational_roots};

fn main() {
    // Exact rationals: no rounding, no overflow.
    let third = Rational::new(1, 3).unwrap_or_else(Rational::zero);
    assert_eq!((&third + &third).to_string(), "2/3");
    let huge = Rational::parse("123456789012345678901234567890").unwrap_or_default();
    assert_eq!((&huge * &huge).to_string().len(), 59);

    // Polynomials in the variables x = x0 and y = x1.
    let x = Poly::var(0, 2);
    let y = Poly::var(1, 2);
    let one = Poly::one(2);
    let numerator = &(&x.pow(2) * &y) - &y; // x²y − y
    let denominator = &(&x * &y) + &y; // xy + y

    // Cancel the common factor: (x²y − y) / (xy + y) = x − 1.
    let (common, reduced_numerator, reduced_denominator) = cofactors(&numerator, &denominator);
    assert_eq!(common, &(&x + &one) * &y);
    assert_eq!(reduced_numerator, &x - &one);
    assert!(reduced_denominator.is_one());
    assert_eq!(gcd(&numerator, &Poly::zero(2)), numerator.primitive_part());

    // Factorisation multiplies back exactly.
    let factorisation = factor(&numerator);
    assert_eq!(
        factorisation.to_string_with_names(&["x", "y"]),
        "y*(x - 1)*(x + 1)"
    );
    assert_eq!(factorisation.expand(), numerator);

    // Rational roots of a univariate polynomial, with multiplicities.
    let t = Poly::var(0, 1);
    let cubic = (&t.scale(&Rational::from(2)) - &Poly::one(1)) * (&t + &Poly::one(1)).pow(2);
    let roots = rational_roots(&cubic).unwrap_or_default();
    assert_eq!(
        roots,
        vec![(Rational::from(-1), 2), (Rational::new(1, 2).unwrap(), 1)]
    );

    // Eliminating x from x² + y² − 1 = 0 and x = y with a resultant.
    let circle = &(&x.pow(2) + &y.pow(2)) - &one;
    let eliminated = circle.resultant(&(&x - &y), 0);
    assert_eq!(eliminated.to_string_with_names(&["x", "y"]), "2*y^2 - 1");
}
