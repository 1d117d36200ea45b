//! The classifier of the differential suite checked on hand-made cases: in every class, a case
//! with a wrong reference value or a wrong expectation must come out wrong, and the same case
//! with the right one ok, so that a class whose comparison could not fail is caught.

use super::*;

/// The classifier itself: hand-made cases with a wrong reference (e^{−t} ↦ 1/(s + 1) is 0.5 at
/// s = 1, not 0.6) or a wrong expectation must come out wrong, and right ones ok.
#[test]
fn a_disagreeing_reference_is_classified_as_wrong() {
    let case = |text: &str| serde_json::from_str::<Value>(text).expect("a hand-made case");
    let wrong = |outcome: Result<Outcome, String>| matches!(outcome, Ok(Outcome::Wrong(_)));
    let ok = |outcome: Result<Outcome, String>| matches!(outcome, Ok(Outcome::Ok));
    assert!(ok(laplace_case(&case(
        r#"{"input": "exp(-t)", "points": [[1.0, 0.5]]}"#
    ))));
    assert!(wrong(laplace_case(&case(
        r#"{"input": "exp(-t)", "points": [[1.0, 0.6]]}"#
    ))));
    assert!(wrong(ilaplace_case(&case(
        r#"{"input": "1/(s + 1)", "points": [[0.0, 2.0]]}"#
    ))));
    // x has an elementary antiderivative, so answering it when told "must decline" is wrong.
    let integral = r#"{"integrand": "x", "kind": "KIND", "interval": ["0", "1"], "definite": 0.5, "points": [[0.5, 0.5]]}"#;
    assert!(ok(integrate_case(&case(
        &integral.replace("KIND", "elementary")
    ))));
    assert!(wrong(integrate_case(&case(
        &integral.replace("KIND", "nonelementary")
    ))));
    let system = r#"{"a": [["1", "1"], ["1", "-1"]], "b": ["2", "0"], "kind": "KIND", "rank_a": 2, "rank_augmented": 2, "points": [{"x": [1.0, 1.0]}]}"#;
    assert!(ok(linsolve_case(&case(&system.replace("KIND", "unique")))));
    assert!(wrong(linsolve_case(&case(&system.replace("KIND", "none")))));
    let matrix = r#"{"matrix": [["2", "0"], ["0", "3"]], "exact": true, "eigenvalues": [{"re": 2.0, "im": 0.0, "multiplicity": 1, "geometric": 1}, {"re": THREE, "im": 0.0, "multiplicity": 1, "geometric": 1}]}"#;
    assert!(ok(eig_case(&case(&matrix.replace("THREE", "3.0")))));
    assert!(wrong(eig_case(&case(&matrix.replace("THREE", "3.001")))));
    let ode =
        r#"{"equation": "y'(t) + y(t) = 0", "initial": [[0, "1"]], "points": [[1.0, VALUE]]}"#;
    assert!(ok(dsolve_case(&case(
        &ode.replace("VALUE", "0.36787944117144233")
    ))));
    assert!(wrong(dsolve_case(&case(&ode.replace("VALUE", "0.5")))));
    let series = r#"{"input": "exp(x)", "point": "0", "order": 2, "points": [[0.5, VALUE]]}"#;
    assert!(ok(taylor_case(&case(&series.replace("VALUE", "1.5")))));
    assert!(wrong(taylor_case(&case(
        &series.replace("VALUE", "1.6487212707001282")
    ))));
    assert!(wrong(limit_case(&case(
        r#"{"input": "sin(x)/x", "point": "0", "approach": "both", "limit": "oo"}"#
    ))));
    let transform = r#"{"input": "exp(-abs(x))", "points": [[1.0, VALUE, 0.0]]}"#;
    assert!(ok(fourier_case(&case(&transform.replace("VALUE", "1.0")))));
    assert!(wrong(fourier_case(&case(
        &transform.replace("VALUE", "1.1")
    ))));
    let inverse = r#"{"real": "2/(w^2 + 1)", "imaginary": "0", "points": [[1.0, VALUE]]}"#;
    assert!(ok(ifourier_case(&case(
        &inverse.replace("VALUE", "0.36787944117144233")
    ))));
    assert!(wrong(ifourier_case(&case(
        &inverse.replace("VALUE", "0.5")
    ))));
    let system = r#"{"equations": ["x^2 + y^2 - 5 = 0", "x - y - 1 = 0"], "unknowns": ["x", "y"], "solutions": [[-1.0, -2.0], [2.0, SECOND]]}"#;
    assert!(ok(polynomial_system_case(&case(
        &system.replace("SECOND", "1.0")
    ))));
    assert!(wrong(polynomial_system_case(&case(
        &system.replace("SECOND", "1.5")
    ))));
    // t·y' + y = 0 with y(1) = 2 is y = 2/t: 2/1.5 at t = 1.5.
    let first_order = r#"{"equation": "t*y'(t) + y(t) = 0", "point": "1", "initial": [[0, "2"]], "points": [[1.5, VALUE]]}"#;
    assert!(ok(ode_class_case(&case(
        &first_order.replace("VALUE", "1.3333333333333333")
    ))));
    assert!(wrong(ode_class_case(&case(
        &first_order.replace("VALUE", "1.3")
    ))));
    // y²y' + y + t·y' + 4t = 0 is exact with the potential y³/3 + t·y + 2t², so y(1) = 3 gives
    // the implicit y³/3 + t·y + 2t² = 14, which y = 3 at t = 1 satisfies and y = 3.1 does not.
    let implicit = r#"{"equation": "y(t)^2*y'(t) + y(t) + y'(t)*t + 4*t = 0", "point": "1", "initial": [[0, "3"]], "points": [[1.0, VALUE]]}"#;
    assert!(matches!(
        ode_class_case(&case(&implicit.replace("VALUE", "3.0"))),
        Ok(Outcome::Declined(_))
    ));
    assert!(wrong(ode_class_case(&case(
        &implicit.replace("VALUE", "3.1")
    ))));
}
