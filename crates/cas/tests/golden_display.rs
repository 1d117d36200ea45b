//! Golden tests for display math: long sums broken across lines, and the lab sheet's
//! rotation matrices (1.11) as bracketed matrices. Snapshots live in `tests/snapshots/`
//! (rewrite them with `INSTA_UPDATE=always`).

use symlab_cas::{
    Matrix, coord, cos, eq, matrix, print_latex_display, print_typst_display, sin, sym,
};

#[test]
fn a_long_sum_is_broken_across_lines_and_a_short_one_is_not() {
    let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
    let [l_1, l_s2, m_g2, g] = [sym("l_1"), sym("l_S2"), sym("m_G2"), sym("g")];
    let long = l_1 * l_s2 * m_g2 * phi_1.ddot() * cos(phi_1 - phi_2)
        + l_1 * l_s2 * m_g2 * phi_2.dot().pow(2) * sin(phi_1 - phi_2)
        + sym("J_G1xx") * phi_1.ddot()
        - g * l_1 * m_g2 * sin(phi_1)
        - g * sym("l_S1") * sym("m_G1") * sin(phi_1);
    let short = l_1 + l_s2;
    assert!(
        !print_latex_display(short, 72).contains("aligned"),
        "a short sum stays on one line"
    );
    let rendered = format!(
        "latex: {}\ntypst: {}\nequation latex: {}\nequation typst: {}",
        print_latex_display(long, 72),
        print_typst_display(long, 72),
        eq(sym("Q_1"), long).to_latex_display(),
        eq(sym("Q_1"), long).to_typst_display(),
    );
    insta::assert_snapshot!("long_sum_broken", rendered);
}

/// The elementary rotations as the sheet prints them in (1.11).
fn sheet_rotations() -> [Matrix; 3] {
    let [phi_x, phi_y, phi_z] = [sym("phi_x"), sym("phi_y"), sym("phi_z")];
    [
        matrix![
            [1, 0, 0],
            [0, cos(phi_x), -sin(phi_x)],
            [0, sin(phi_x), cos(phi_x)]
        ],
        matrix![
            [cos(phi_y), 0, -sin(phi_y)],
            [0, 1, 0],
            [sin(phi_y), 0, cos(phi_y)]
        ],
        matrix![
            [cos(phi_z), sin(phi_z), 0],
            [-sin(phi_z), cos(phi_z), 0],
            [0, 0, 1]
        ],
    ]
}

#[test]
fn the_sheets_rotation_matrices_print_as_bracketed_matrices() {
    let [r_x, r_y, r_z] = sheet_rotations();
    let rendered: Vec<String> = [("R_x", &r_x), ("R_y", &r_y), ("R_z", &r_z)]
        .iter()
        .map(|(name, matrix)| {
            format!(
                "{name}\nlatex: {}\ntypst: {}\nplain: {}",
                matrix.to_latex(),
                matrix.to_typst(),
                matrix.to_plain()
            )
        })
        .collect();
    insta::assert_snapshot!("sheet_rotation_matrices", rendered.join("\n\n"));
}

#[test]
fn names_with_a_dot_prefix_print_with_a_dot_accent() {
    // The lab sheet names ẏ(0) `dot_y0` (Table 1.1).
    let name = sym("dot_y0");
    assert_eq!(name.to_latex(), "\\dot{y}_{0}");
    assert_eq!(name.to_typst(), "dot(y)_0");
    assert_eq!(name.to_plain(), "y\u{307}₀");
    assert_eq!(sym("ddot_phi_1").to_latex(), "\\ddot{\\varphi}_{1}");
}
