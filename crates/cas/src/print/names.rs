//! Typesetting of symbol names: Greek letters, subscripts from underscores
//! and trailing digits.
//!
//! Invariant: a name is split the same way for every back end — `phi_1` is
//! the base `phi` with subscript `1`, `J_G1xx` is `J` with `G1xx`, `x1` is `x`
//! with `1`, `phi_x_t` is `phi` with the subscript name `x_t` (split again
//! recursively) — so the three outputs always agree. A name that starts with `dot_` or
//! `ddot_` is the rest of the name with one or two dots over its base (`dot_y0` is ẏ₀, the
//! lab sheet's name for ẏ(0)).

/// The time-derivative accent a name asks for with a `dot_`/`ddot_` prefix, and the rest.
fn accent(name: &str) -> (u32, &str) {
    for (prefix, dots) in [("ddot_", 2), ("dot_", 1)] {
        if let Some(rest) = name.strip_prefix(prefix).filter(|rest| !rest.is_empty()) {
            return (dots, rest);
        }
    }
    (0, name)
}

/// A name split into a base and an optional subscript name.
pub(crate) struct SplitName<'a> {
    pub(crate) base: &'a str,
    pub(crate) subscript: Option<&'a str>,
}

/// Splits `name` at its first underscore, or before trailing digits.
pub(crate) fn split(name: &str) -> SplitName<'_> {
    if let Some((base, subscript)) = name.split_once('_')
        && !base.is_empty()
        && !subscript.is_empty()
    {
        return SplitName {
            base,
            subscript: Some(subscript),
        };
    }
    let digits_start = name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    if digits_start > 0 && digits_start < name.len() && !name.contains('_') {
        return SplitName {
            base: &name[..digits_start],
            subscript: Some(&name[digits_start..]),
        };
    }
    SplitName {
        base: name,
        subscript: None,
    }
}

/// (name, Unicode letter, LaTeX command, Typst name) for the Greek letters.
const GREEK: &[(&str, &str, &str, &str)] = &[
    ("alpha", "α", "\\alpha", "alpha"),
    ("beta", "β", "\\beta", "beta"),
    ("gamma", "γ", "\\gamma", "gamma"),
    ("delta", "δ", "\\delta", "delta"),
    ("epsilon", "ε", "\\varepsilon", "epsilon"),
    ("zeta", "ζ", "\\zeta", "zeta"),
    ("eta", "η", "\\eta", "eta"),
    ("theta", "θ", "\\theta", "theta"),
    ("iota", "ι", "\\iota", "iota"),
    ("kappa", "κ", "\\kappa", "kappa"),
    ("lambda", "λ", "\\lambda", "lambda"),
    ("mu", "μ", "\\mu", "mu"),
    ("nu", "ν", "\\nu", "nu"),
    ("xi", "ξ", "\\xi", "xi"),
    ("pi", "π", "\\pi", "pi"),
    ("rho", "ρ", "\\rho", "rho"),
    ("sigma", "σ", "\\sigma", "sigma"),
    ("tau", "τ", "\\tau", "tau"),
    ("upsilon", "υ", "\\upsilon", "upsilon"),
    ("phi", "φ", "\\varphi", "phi"),
    ("chi", "χ", "\\chi", "chi"),
    ("psi", "ψ", "\\psi", "psi"),
    ("omega", "ω", "\\omega", "omega"),
    ("Gamma", "Γ", "\\Gamma", "Gamma"),
    ("Delta", "Δ", "\\Delta", "Delta"),
    ("Theta", "Θ", "\\Theta", "Theta"),
    ("Lambda", "Λ", "\\Lambda", "Lambda"),
    ("Xi", "Ξ", "\\Xi", "Xi"),
    ("Pi", "Π", "\\Pi", "Pi"),
    ("Sigma", "Σ", "\\Sigma", "Sigma"),
    ("Phi", "Φ", "\\Phi", "Phi"),
    ("Psi", "Ψ", "\\Psi", "Psi"),
    ("Omega", "Ω", "\\Omega", "Omega"),
];

fn greek(base: &str) -> Option<&'static (&'static str, &'static str, &'static str, &'static str)> {
    GREEK.iter().find(|entry| entry.0 == base)
}

/// The base in LaTeX: a Greek command, a single letter, or `\mathrm{word}`.
pub(crate) fn latex_base(base: &str) -> String {
    match greek(base) {
        Some(entry) => entry.2.to_string(),
        None if base.chars().count() == 1 => base.to_string(),
        None => format!("\\mathrm{{{}}}", base.replace('_', "\\_")),
    }
}

/// Splits a subscript name further only at underscores (`x_t`), so that
/// `S1` in `l_S1` stays one subscript.
fn split_subscript(text: &str) -> SplitName<'_> {
    match text.split_once('_') {
        Some((base, subscript)) if !base.is_empty() && !subscript.is_empty() => SplitName {
            base,
            subscript: Some(subscript),
        },
        _ => SplitName {
            base: text,
            subscript: None,
        },
    }
}

/// The subscript part in LaTeX, e.g. `_{1}`, `_{S1}`, `_{x_{t}}`.
pub(crate) fn latex_subscript(subscript: Option<&str>) -> String {
    match subscript {
        None => String::new(),
        Some(text) => {
            let inner = split_subscript(text);
            let base = match greek(inner.base) {
                Some(entry) => entry.2.to_string(),
                None => inner.base.to_string(),
            };
            format!("_{{{base}{}}}", latex_subscript(inner.subscript))
        }
    }
}

/// A whole name in LaTeX.
pub(crate) fn latex_name(name: &str) -> String {
    let (dots, name) = accent(name);
    let parts = split(name);
    let base = latex_base(parts.base);
    let base = match dots {
        1 => format!("\\dot{{{base}}}"),
        2 => format!("\\ddot{{{base}}}"),
        _ => base,
    };
    format!("{base}{}", latex_subscript(parts.subscript))
}

/// The base in Typst math: a Greek name, a single letter, or a quoted word.
pub(crate) fn typst_base(base: &str) -> String {
    match greek(base) {
        Some(entry) => entry.3.to_string(),
        None if base.chars().count() == 1 && base.chars().all(|c| c.is_ascii_alphabetic()) => {
            base.to_string()
        }
        None => format!("\"{base}\""),
    }
}

/// The subscript part in Typst: `_1`, `_"S1"`, `_(x_t)`.
pub(crate) fn typst_subscript(subscript: Option<&str>) -> String {
    match subscript {
        None => String::new(),
        Some(text) => {
            let inner = split_subscript(text);
            let base = match greek(inner.base) {
                Some(entry) => entry.3.to_string(),
                None if inner.base.chars().count() == 1
                    || inner.base.chars().all(|c| c.is_ascii_digit()) =>
                {
                    inner.base.to_string()
                }
                None => format!("\"{}\"", inner.base),
            };
            match inner.subscript {
                None => format!("_{base}"),
                Some(_) => format!("_({base}{})", typst_subscript(inner.subscript)),
            }
        }
    }
}

/// A whole name in Typst math.
pub(crate) fn typst_name(name: &str) -> String {
    let (dots, name) = accent(name);
    let parts = split(name);
    let base = typst_base(parts.base);
    let base = match dots {
        1 => format!("dot({base})"),
        2 => format!("dot.double({base})"),
        _ => base,
    };
    format!("{base}{}", typst_subscript(parts.subscript))
}

/// The base in Unicode: a Greek letter or the text itself.
pub(crate) fn unicode_base(base: &str) -> String {
    match greek(base) {
        Some(entry) => entry.1.to_string(),
        None => base.to_string(),
    }
}

/// The subscript part in Unicode: subscript characters where every character
/// has one (`₁`, `ₜ`), otherwise `_` and the text.
pub(crate) fn unicode_subscript(subscript: Option<&str>) -> String {
    let Some(text) = subscript else {
        return String::new();
    };
    let converted: Option<String> = text.chars().map(subscript_char).collect();
    match converted {
        Some(small) => small,
        None => {
            let inner = split_subscript(text);
            format!(
                "_{}{}",
                unicode_base(inner.base),
                unicode_subscript(inner.subscript)
            )
        }
    }
}

/// A whole name in Unicode, e.g. `φ₁`, `l_S1`.
pub(crate) fn unicode_name(name: &str) -> String {
    let (dots, name) = accent(name);
    let parts = split(name);
    let accent_marks = match dots {
        1 => "\u{307}",
        2 => "\u{308}",
        _ => "",
    };
    format!(
        "{}{accent_marks}{}",
        unicode_base(parts.base),
        unicode_subscript(parts.subscript)
    )
}

fn subscript_char(c: char) -> Option<char> {
    const DIGITS: [char; 10] = ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'];
    if let Some(digit) = c.to_digit(10) {
        return Some(DIGITS[digit as usize]);
    }
    Some(match c {
        'a' => 'ₐ',
        'e' => 'ₑ',
        'h' => 'ₕ',
        'i' => 'ᵢ',
        'j' => 'ⱼ',
        'k' => 'ₖ',
        'l' => 'ₗ',
        'm' => 'ₘ',
        'n' => 'ₙ',
        'o' => 'ₒ',
        'p' => 'ₚ',
        'r' => 'ᵣ',
        's' => 'ₛ',
        't' => 'ₜ',
        'u' => 'ᵤ',
        'v' => 'ᵥ',
        'x' => 'ₓ',
        _ => return None,
    })
}

/// Superscript form of an integer's text (`-12` → `⁻¹²`).
pub(crate) fn superscript_integer(text: &str) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    text.chars()
        .map(|c| match c.to_digit(10) {
            Some(digit) => DIGITS[digit as usize],
            None => '⁻',
        })
        .collect()
}
