//! Brown's dense modular gcd over word-size primes: the first method [`crate::gcd()`]
//! tries, for polynomials whose coefficients are machine integers (after clearing
//! denominators) and whose dense size is modest.
//!
//! The algorithm is Brown's (W. S. Brown, "On Euclid's algorithm and the
//! computation of polynomial greatest common divisors", J. ACM 18, 1971;
//! Geddes, Czapor & Labahn, *Algorithms for Computer Algebra*, §7.4, MGCD and
//! PGCD): the gcd is computed modulo primes p < 2³¹; modulo p the last
//! variable is eliminated by evaluation at points and the image gcds are
//! combined by Newton interpolation, recursively down to univariate Euclid;
//! the leading-coefficient problem is solved by scaling every image with
//! `γ = gcd(lc(a), lc(b))` and taking the primitive part after interpolation.
//! The images of several primes are combined by the Chinese remainder
//! theorem into symmetric residues (up to four primes, so coefficients up to
//! about 2¹²³). An interpolation stops when one more point leaves it
//! unchanged, when it has `bound + 1` points, or — for the second and later
//! values of an outer variable — after `hint + 1` points, the hint being the
//! degree its previous sibling needed (see [`gcd_modulo_prime`]).
//!
//! Speed (the bench gcd of `crates/cas/benches/core.rs`, see BENCHMARKS.md):
//! no hardware division in the inner loops (Barrett reduction, reductions
//! postponed while Horner values fit a `u64`, division-free remainders),
//! chunks stored flat and power-major so evaluation vectorises, and
//! per-level [`Workspace`]s so the loops hardly allocate.
//!
//! Invariant: a result is never a guess. A nontrivial candidate is returned
//! only after exact division of both inputs over Z (checked `i64`, redone in
//! checked `i128` on overflow; no rounding); the only answer given without a
//! division is
//! "coprime", and only when an image modulo a prime that divides neither
//! leading coefficient has degree zero, which proves it (the image of the
//! gcd divides the gcd of the images, so a lucky image never has a smaller
//! degree). Anything that does not fit — coefficients beyond `i64`, a dense
//! size above [`MAX_DENSE_SIZE`], exhausted primes, an overflow — returns
//! `None`, and the caller uses its other algorithms.

use std::cmp::Ordering;
use std::sync::OnceLock;

use crate::poly::Poly;
use crate::rational::Rational;

/// Inputs whose dense size (the product of `degree + 1` over the variables)
/// is above this are left to the other algorithms.
pub(crate) const MAX_DENSE_SIZE: usize = 1 << 16;

/// Dense sizes above this many times the number of terms are left to the
/// other algorithms too: the dense method would mostly compute zeros.
const MAX_DENSITY_RATIO: usize = 64;

/// How many primes are combined at most (the CRT modulus stays below 2¹²⁴).
const MAX_PRIMES: usize = 4;

/// The primes used, largest first: the four largest primes below 2³¹, so
/// that a product of two residues fits a `u64`.
fn primes() -> &'static [u64] {
    static PRIMES: OnceLock<Vec<u64>> = OnceLock::new();
    PRIMES.get_or_init(|| {
        let mut found = Vec::with_capacity(MAX_PRIMES);
        let mut candidate = (1u64 << 31) - 1;
        while found.len() < MAX_PRIMES {
            if is_prime_below_2_32(candidate) {
                found.push(candidate);
            }
            candidate -= 2;
        }
        found
    })
}

/// Deterministic Miller–Rabin for `n < 2³²`: the bases 2, 7 and 61 are
/// enough below 4 759 123 141 (Jaeschke 1993).
fn is_prime_below_2_32(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    for small in [2u64, 3, 5, 7, 11, 13, 61] {
        if n.is_multiple_of(small) {
            return n == small;
        }
    }
    let field = Field::new(n);
    let mut odd = n - 1;
    let mut twos = 0;
    while odd.is_multiple_of(2) {
        odd /= 2;
        twos += 1;
    }
    'bases: for base in [2u64, 7, 61] {
        let mut x = field.power(base % n, odd);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..twos {
            x = field.mul(x, x);
            if x == n - 1 {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

/// Arithmetic modulo a prime below 2³² (all values reduced, below `prime`).
///
/// Products are reduced by Barrett's method (P. Barrett, CRYPTO '86) with
/// `barrett = ⌊(2⁶⁴ − 1) / prime⌋`: the estimated quotient is at most two
/// below the true one, so two conditional subtractions finish the
/// reduction, and no hardware division runs in the inner loops.
#[derive(Clone, Copy, Debug)]
struct Field {
    prime: u64,
    barrett: u64,
}

impl Field {
    fn new(prime: u64) -> Field {
        Field {
            prime,
            barrett: u64::MAX / prime,
        }
    }

    fn add(self, left: u64, right: u64) -> u64 {
        let sum = left + right;
        if sum >= self.prime {
            sum - self.prime
        } else {
            sum
        }
    }

    fn sub(self, left: u64, right: u64) -> u64 {
        if left >= right {
            left - right
        } else {
            left + self.prime - right
        }
    }

    fn mul(self, left: u64, right: u64) -> u64 {
        self.reduce(left * right)
    }

    /// `value mod prime` for any `u64` (Barrett): the estimated quotient
    /// `⌊value·barrett / 2⁶⁴⌋` is at most two below `⌊value / prime⌋`.
    fn reduce(self, value: u64) -> u64 {
        let quotient = ((u128::from(value) * u128::from(self.barrett)) >> 64) as u64;
        let mut remainder = value - quotient * self.prime;
        if remainder >= self.prime {
            remainder -= self.prime;
        }
        if remainder >= self.prime {
            remainder -= self.prime;
        }
        remainder
    }

    /// How many Horner steps `acc·point + c` can run on a reduced `acc`
    /// before the value might leave a `u64`: each step adds the bits of
    /// `point` (and at most one carry) to a value below 2³².
    fn lazy_steps(point: u64) -> usize {
        let bits = 64 - point.leading_zeros() as usize;
        (31 / (bits + 1)).max(1)
    }

    fn power(self, mut base: u64, mut exponent: u64) -> u64 {
        let mut result = 1;
        while exponent > 0 {
            if exponent & 1 == 1 {
                result = self.mul(result, base);
            }
            base = self.mul(base, base);
            exponent >>= 1;
        }
        result
    }

    /// The inverse of a nonzero value (extended Euclid).
    fn inverse(self, value: u64) -> u64 {
        let (mut old_r, mut r) = (value as i64, self.prime as i64);
        let (mut old_s, mut s) = (1i64, 0i64);
        while r != 0 {
            let quotient = old_r / r;
            (old_r, r) = (r, old_r - quotient * r);
            (old_s, s) = (s, old_s - quotient * s);
        }
        old_s.rem_euclid(self.prime as i64) as u64
    }

    fn residue_of(self, value: i64) -> u64 {
        value.rem_euclid(self.prime as i64) as u64
    }

    // Univariate polynomials modulo p: dense, lowest power first, no
    // trailing zeros (the zero polynomial is empty).

    fn trim(poly: &mut Vec<u64>) {
        while poly.last() == Some(&0) {
            poly.pop();
        }
    }

    /// `poly(point)` by Horner's rule, reducing only every
    /// [`Field::lazy_steps`] steps (evaluation points are small integers).
    fn evaluate(self, poly: &[u64], point: u64) -> u64 {
        let steps = Field::lazy_steps(point);
        let mut value = 0u64;
        // A countdown, not `count % steps`: a division per step would cost
        // more than the reductions it saves.
        let mut until_reduction = steps;
        for &coefficient in poly.iter().rev() {
            value = value * point + coefficient;
            until_reduction -= 1;
            if until_reduction == 0 {
                value = self.reduce(value);
                until_reduction = steps;
            }
        }
        self.reduce(value)
    }

    fn scale(self, poly: &mut [u64], factor: u64) {
        for coefficient in poly {
            *coefficient = self.mul(*coefficient, factor);
        }
    }

    fn monic(self, poly: &mut [u64]) {
        if let Some(&leading) = poly.last()
            && leading != 1
        {
            self.scale(poly, self.inverse(leading));
        }
    }

    /// A nonzero constant multiple of `first mod second`, in place
    /// (`second` nonzero): each step replaces `first` by
    /// `lc(second)·first − lc(first)·x^s·second`, which needs no inverse —
    /// the gcd only cares about remainders up to a unit, and an inverse
    /// (an extended Euclid of hardware divisions) per step was the slowest
    /// part of the univariate gcds.
    fn remainder(self, first: &mut Vec<u64>, second: &[u64]) {
        let degree = second.len() - 1;
        let second_leading = second[degree];
        while first.len() > degree {
            let shift = first.len() - 1 - degree;
            let first_leading = first[first.len() - 1];
            first.pop();
            // Both products are below 2⁶², so their sum is one reduction.
            let negated_leading = self.sub(0, first_leading);
            for slot in &mut first[..shift] {
                *slot = self.mul(*slot, second_leading);
            }
            for (slot, &coefficient) in first[shift..].iter_mut().zip(&second[..degree]) {
                *slot = self.reduce(*slot * second_leading + negated_leading * coefficient);
            }
            Field::trim(first);
        }
    }

    /// The monic gcd (Euclid over the field); gcd(0, 0) = 0.
    fn gcd(self, first: &[u64], second: &[u64]) -> Vec<u64> {
        self.gcd_of_owned(first.to_vec(), second.to_vec())
    }

    /// [`Field::gcd`] reusing the two buffers.
    fn gcd_of_owned(self, mut first: Vec<u64>, mut second: Vec<u64>) -> Vec<u64> {
        self.gcd_in_place(&mut first, &mut second);
        first
    }

    /// The monic gcd of the two buffers, left in `first` (`second` is
    /// scratch afterwards).
    fn gcd_in_place(self, first: &mut Vec<u64>, second: &mut Vec<u64>) {
        Field::trim(first);
        Field::trim(second);
        while !second.is_empty() {
            self.remainder(first, second);
            std::mem::swap(first, second);
        }
        self.monic(first);
    }

    /// `poly ← poly · (x − point)`.
    fn multiply_by_linear(self, poly: &mut Vec<u64>, point: u64) {
        poly.push(0);
        for index in (0..poly.len()).rev() {
            let shifted = if index > 0 { poly[index - 1] } else { 0 };
            poly[index] = self.sub(shifted, self.mul(point, poly[index]));
        }
    }

    /// `dividend / divisor` when the division is exact (it is, where used:
    /// dividing by a content or by a gcd of contents).
    fn quotient(self, dividend: &[u64], divisor: &[u64]) -> Vec<u64> {
        let mut remainder = dividend.to_vec();
        Field::trim(&mut remainder);
        let degree = divisor.len() - 1;
        if remainder.len() <= degree {
            return Vec::new();
        }
        let leading_inverse = self.inverse(divisor[degree]);
        let mut quotient = vec![0; remainder.len() - degree];
        for shift in (0..quotient.len()).rev() {
            let factor = self.mul(remainder[shift + degree], leading_inverse);
            quotient[shift] = factor;
            if factor != 0 {
                for (index, &coefficient) in divisor.iter().enumerate() {
                    let slot = &mut remainder[index + shift];
                    *slot = self.sub(*slot, self.mul(factor, coefficient));
                }
            }
        }
        quotient
    }

    fn product(self, left: &[u64], right: &[u64]) -> Vec<u64> {
        if left.is_empty() || right.is_empty() {
            return Vec::new();
        }
        let mut result = vec![0; left.len() + right.len() - 1];
        for (i, &l) in left.iter().enumerate() {
            if l == 0 {
                continue;
            }
            for (j, &r) in right.iter().enumerate() {
                result[i + j] = self.add(result[i + j], self.mul(l, r));
            }
        }
        result
    }
}

/// A polynomial modulo p in the variables `0..k` of a shape: its nonzero
/// terms `(flat index, coefficient)` in increasing flat index, where the
/// flat index is the mixed-radix number of the exponents with variable 0
/// most significant (so flat order is lex order).
type ModPoly = Vec<(usize, u64)>;

/// The chunks of a polynomial in variables `0..k` seen as a polynomial in
/// `0..k-1` with coefficients in `Z_p[x_{k-1}]`, stored flat so that
/// splitting a polynomial allocates three vectors, not one per chunk:
/// chunk `i` has inner index `indices[i]` (increasing) and the dense
/// coefficient `data[i·stride..i·stride + lengths[i]]` (no trailing zeros).
struct Chunks {
    indices: Vec<usize>,
    lengths: Vec<usize>,
    data: Vec<u64>,
    stride: usize,
    /// The same coefficients power-major (`columns[power · len + chunk]`),
    /// made by [`Chunks::transpose`] for evaluation.
    columns: Vec<u64>,
}

impl Chunks {
    fn of(poly: &ModPoly, last_dim: usize) -> Chunks {
        // Terms come in increasing index, so a division is needed only when
        // a term passes the end of the current chunk.
        let mut indices = Vec::new();
        let mut lengths = Vec::new();
        let mut powers = Vec::with_capacity(poly.len());
        let (mut base, mut end) = (0usize, 0usize);
        for &(index, _) in poly {
            if indices.is_empty() || index >= end {
                let outer = index / last_dim;
                base = outer * last_dim;
                end = base + last_dim;
                indices.push(outer);
                lengths.push(0);
            }
            powers.push((indices.len() - 1, index - base));
        }
        let mut data = vec![0; indices.len() * last_dim];
        for (&(chunk, power), &(_, coefficient)) in powers.iter().zip(poly) {
            data[chunk * last_dim + power] = coefficient;
            lengths[chunk] = power + 1;
        }
        Chunks {
            indices,
            lengths,
            data,
            stride: last_dim,
            columns: Vec::new(),
        }
    }

    fn len(&self) -> usize {
        self.indices.len()
    }

    fn chunk(&self, chunk: usize) -> &[u64] {
        let start = chunk * self.stride;
        &self.data[start..start + self.lengths[chunk]]
    }

    fn iter(&self) -> impl Iterator<Item = (usize, &[u64])> + '_ {
        (0..self.len()).map(|chunk| (self.indices[chunk], self.chunk(chunk)))
    }

    fn leading(&self) -> Option<&[u64]> {
        self.len().checked_sub(1).map(|last| self.chunk(last))
    }

    /// Fills `columns` from `data` (after the last change to `data`).
    fn transpose(&mut self) {
        let (count, longest) = (self.len(), self.longest());
        self.columns.clear();
        self.columns.resize(count * longest, 0);
        for chunk in 0..count {
            for power in 0..self.lengths[chunk] {
                self.columns[power * count + chunk] = self.data[chunk * self.stride + power];
            }
        }
    }

    fn longest(&self) -> usize {
        self.lengths.iter().copied().max().unwrap_or(0)
    }

    /// Divides every chunk by `divisor` (an exact division).
    fn divide_each(&mut self, field: Field, divisor: &[u64]) {
        if divisor.len() == 1 {
            return;
        }
        for chunk in 0..self.len() {
            let quotient = field.quotient(self.chunk(chunk), divisor);
            let start = chunk * self.stride;
            self.data[start..start + self.stride].fill(0);
            self.data[start..start + quotient.len()].copy_from_slice(&quotient);
            self.lengths[chunk] = quotient.len();
        }
    }
}

/// The gcd of all `chunks`: 1 at once when one is a constant (the usual
/// case: a leading coefficient is often a number), else Euclid from the
/// shortest up, stopping as soon as it reaches 1.
fn content_of<'a>(field: Field, chunks: impl Iterator<Item = &'a [u64]>) -> Vec<u64> {
    let mut by_length: Vec<&[u64]> = Vec::new();
    for chunk in chunks {
        if chunk.len() == 1 {
            return vec![1];
        }
        by_length.push(chunk);
    }
    by_length.sort_by_key(|chunk| chunk.len());
    let mut gcd: Vec<u64> = Vec::new();
    for chunk in by_length {
        gcd = field.gcd(&gcd, chunk);
        if gcd.len() == 1 {
            break;
        }
    }
    gcd
}

/// `gcd(first, second)`, without Euclid when one is a constant.
fn gcd_unless_constant(field: Field, first: &[u64], second: &[u64]) -> Vec<u64> {
    if first.len() == 1 || second.len() == 1 {
        vec![1]
    } else {
        field.gcd(first, second)
    }
}

/// The values of all chunks at `point`, in chunk order, into `values`.
///
/// Horner's rule runs power by power across all chunks rather than chunk by
/// chunk, on the power-major `columns` (see [`Chunks::transpose`]): the
/// chunks' multiply–add chains are independent and contiguous, so the
/// compiler vectorises them and the processor overlaps them. The zeros
/// above a chunk's length do not change its value.
fn evaluate_chunks(field: Field, chunks: &Chunks, point: u64, values: &mut Vec<u64>) {
    let count = chunks.len();
    values.clear();
    values.resize(count, 0);
    let longest = chunks.longest();
    debug_assert_eq!(
        chunks.columns.len(),
        count * longest,
        "chunks not transposed"
    );
    let steps = Field::lazy_steps(point);
    let mut until_reduction = steps;
    for power in (0..longest).rev() {
        let column = &chunks.columns[power * count..(power + 1) * count];
        for (value, &coefficient) in values.iter_mut().zip(column) {
            *value = *value * point + coefficient;
        }
        until_reduction -= 1;
        if until_reduction == 0 {
            for value in values.iter_mut() {
                *value = field.reduce(*value);
            }
            until_reduction = steps;
        }
    }
    for value in values.iter_mut() {
        *value = field.reduce(*value);
    }
}

/// The dense univariate image of `chunks` at `point`, into `buffer`
/// (`values` is scratch).
fn evaluate_dense(
    field: Field,
    chunks: &Chunks,
    point: u64,
    length: usize,
    buffer: &mut Vec<u64>,
    values: &mut Vec<u64>,
) {
    evaluate_chunks(field, chunks, point, values);
    buffer.clear();
    buffer.resize(length, 0);
    for (&index, &value) in chunks.indices.iter().zip(values.iter()) {
        buffer[index] = value;
    }
}

/// The image of `chunks` at `point` as a polynomial in one variable fewer
/// (`values` is scratch).
fn evaluate_sparse(field: Field, chunks: &Chunks, point: u64, values: &mut Vec<u64>) -> ModPoly {
    evaluate_chunks(field, chunks, point, values);
    chunks
        .indices
        .iter()
        .zip(values.iter())
        .filter(|&(_, &value)| value != 0)
        .map(|(&index, &value)| (index, value))
        .collect()
}

/// Newton interpolation in the last variable of the images of a gcd: per
/// inner index a dense polynomial, increasing in the index.
type Interpolant = Vec<(usize, Vec<u64>)>;

/// Adds the image `image` at `point` (scaled by `scale`) to the workspace's
/// interpolant by Newton's formula H ← H + (v − H(α))·q(x)/q(α), where the
/// workspace's Newton basis is q = Π (x − αᵢ) over the earlier points.
/// Returns whether H changed.
fn newton_step(
    field: Field,
    workspace: &mut Workspace,
    image: &ModPoly,
    scale: u64,
    point: u64,
) -> bool {
    let Workspace {
        interpolant,
        spare,
        pool,
        newton_basis,
        ..
    } = workspace;
    let basis: &[u64] = newton_basis;
    let basis_inverse = field.inverse(field.evaluate(basis, point));
    let mut changed = false;
    spare.clear();
    // Drained rather than consumed, so that its buffer becomes the next spare.
    let mut previous = std::mem::take(interpolant);
    let mut old = previous.drain(..).peekable();
    let mut new = image.iter().peekable();
    loop {
        let (index, mut dense, target) = match (old.peek(), new.peek()) {
            (None, None) => break,
            (Some((old_index, _)), Some(&&(new_index, value))) if *old_index == new_index => {
                let Some((index, dense)) = old.next() else {
                    break;
                };
                new.next();
                (index, dense, field.mul(value, scale))
            }
            (Some((old_index, _)), Some(&&(new_index, _))) if *old_index < new_index => {
                let Some((index, dense)) = old.next() else {
                    break;
                };
                (index, dense, 0)
            }
            (Some(_), None) => {
                let Some((index, dense)) = old.next() else {
                    break;
                };
                (index, dense, 0)
            }
            (_, Some(&&(new_index, value))) => {
                new.next();
                (
                    new_index,
                    pool.pop()
                        .unwrap_or_else(|| Vec::with_capacity(basis.len() + 4)),
                    field.mul(value, scale),
                )
            }
        };
        let difference = field.sub(target, field.evaluate(&dense, point));
        if difference != 0 {
            changed = true;
            let factor = field.mul(difference, basis_inverse);
            if dense.len() < basis.len() {
                dense.resize(basis.len(), 0);
            }
            for (slot, &term) in dense.iter_mut().zip(basis) {
                *slot = field.add(*slot, field.mul(factor, term));
            }
            Field::trim(&mut dense);
        }
        if dense.is_empty() {
            pool.push(dense);
        } else {
            spare.push((index, dense));
        }
    }
    drop(old);
    std::mem::swap(interpolant, spare);
    *spare = previous;
    changed
}

/// Buffers of one level of [`gcd_modulo_prime`], kept across its calls (one
/// per value of the outer variables), so that the inner loops allocate
/// almost nothing: the interpolant and its spare, the Newton basis, the
/// univariate images and a pool of dense coefficient vectors.
#[derive(Default)]
struct Workspace {
    interpolant: Interpolant,
    spare: Interpolant,
    newton_basis: Vec<u64>,
    a_buffer: Vec<u64>,
    b_buffer: Vec<u64>,
    values: Vec<u64>,
    leaf_image: ModPoly,
    pool: Vec<Vec<u64>>,
}

impl Workspace {
    /// Empties the interpolant, keeping its coefficient vectors in the pool.
    fn recycle_interpolant(&mut self) {
        for (_, mut dense) in self.interpolant.drain(..) {
            dense.clear();
            self.pool.push(dense);
        }
    }
}

/// The gcd modulo p of two nonzero polynomials in the variables `0..k`
/// (`dims[i]` bounds the exponents of variable `i`), normalised so that
/// the coefficient of the lex-leading term is 1 (Brown's PGCD), and the
/// degree in the last variable of the interpolant it was built from.
/// `None` when no good evaluation points were found.
///
/// `degree_hint`, the interpolant degree of the previous call at this level
/// (for the previous value of the caller's variable), stops the
/// interpolation after `hint + 1` points instead of waiting for one more
/// point that confirms it. A wrong hint gives a wrong image, which the
/// exact trial division at the top rejects.
fn gcd_modulo_prime(
    field: Field,
    a: &ModPoly,
    b: &ModPoly,
    dims: &[usize],
    degree_hint: Option<usize>,
    workspaces: &mut [Workspace],
) -> Option<(ModPoly, usize)> {
    let k = dims.len();
    if k == 0 {
        return Some((vec![(0, 1)], 0));
    }
    let last_dim = dims[k - 1];
    if k == 1 {
        let dense = |poly: &ModPoly| {
            let mut result = vec![0; last_dim];
            for &(index, coefficient) in poly {
                result[index] = coefficient;
            }
            result
        };
        let gcd = field.gcd_of_owned(dense(a), dense(b));
        return Some((sparse_of(&gcd), 0));
    }
    let (mut a_chunks, mut b_chunks) = (Chunks::of(a, last_dim), Chunks::of(b, last_dim));
    let a_content = content_of(field, a_chunks.iter().map(|(_, chunk)| chunk));
    let b_content = content_of(field, b_chunks.iter().map(|(_, chunk)| chunk));
    let content_gcd = gcd_unless_constant(field, &a_content, &b_content);
    a_chunks.divide_each(field, &a_content);
    b_chunks.divide_each(field, &b_content);
    a_chunks.transpose();
    b_chunks.transpose();
    let (a_leading, b_leading) = (a_chunks.leading()?, b_chunks.leading()?);
    let gamma = gcd_unless_constant(field, a_leading, b_leading);
    let degree_in_last = |chunks: &Chunks| {
        chunks
            .lengths
            .iter()
            .map(|length| length.saturating_sub(1))
            .max()
            .unwrap_or(0)
    };
    // The interpolated H = gcd · γ / lc(gcd) has at most this degree in
    // the last variable, so this many points plus one determine it.
    let bound =
        degree_in_last(&a_chunks).min(degree_in_last(&b_chunks)) + gamma.len().saturating_sub(1);
    let inner_dims = &dims[..k - 1];
    let (inner_workspaces, own) = workspaces.split_at_mut(k - 1);
    let workspace = own.first_mut()?;
    workspace.recycle_interpolant();
    workspace.newton_basis.clear();
    workspace.newton_basis.push(1);
    let mut leading_index: Option<usize> = None;
    let mut inner_hint: Option<usize> = None;
    let mut points_used = 0usize;
    let mut point = 0u64;
    let max_point = (bound as u64 + 1) * 4 + 64;
    loop {
        point += 1;
        if point > max_point || point >= field.prime {
            return None;
        }
        if field.evaluate(a_leading, point) == 0 || field.evaluate(b_leading, point) == 0 {
            continue;
        }
        let image = if k == 2 {
            // The images are univariate: evaluate straight into dense form.
            let ws = &mut *workspace;
            evaluate_dense(
                field,
                &a_chunks,
                point,
                inner_dims[0],
                &mut ws.a_buffer,
                &mut ws.values,
            );
            evaluate_dense(
                field,
                &b_chunks,
                point,
                inner_dims[0],
                &mut ws.b_buffer,
                &mut ws.values,
            );
            field.gcd_in_place(&mut ws.a_buffer, &mut ws.b_buffer);
            let mut leaf_image = std::mem::take(&mut ws.leaf_image);
            leaf_image.clear();
            leaf_image.extend(
                ws.a_buffer
                    .iter()
                    .enumerate()
                    .filter(|&(_, &coefficient)| coefficient != 0)
                    .map(|(power, &coefficient)| (power, coefficient)),
            );
            leaf_image
        } else {
            let (image, degree) = gcd_modulo_prime(
                field,
                &evaluate_sparse(field, &a_chunks, point, &mut workspace.values),
                &evaluate_sparse(field, &b_chunks, point, &mut workspace.values),
                inner_dims,
                inner_hint,
                inner_workspaces,
            )?;
            inner_hint = Some(degree);
            image
        };
        let image_leading = image.last()?.0;
        match leading_index.map(|current| image_leading.cmp(&current)) {
            // Unlucky point: its image gcd is too large.
            Some(Ordering::Greater) => continue,
            // Every earlier point was unlucky: start again from this one.
            Some(Ordering::Less) => {
                workspace.recycle_interpolant();
                workspace.newton_basis.clear();
                workspace.newton_basis.push(1);
                points_used = 0;
            }
            _ => {}
        }
        leading_index = Some(image_leading);
        let scale = field.evaluate(&gamma, point);
        let changed = newton_step(field, workspace, &image, scale, point);
        // Keep the image's buffer for the next univariate image.
        workspace.leaf_image = image;
        field.multiply_by_linear(&mut workspace.newton_basis, point);
        points_used += 1;
        let hinted = degree_hint.is_some_and(|hint| points_used > hint);
        if (!changed && points_used > 1) || points_used > bound || hinted {
            break;
        }
    }
    let interpolant = &workspace.interpolant;
    let interpolant_degree = interpolant
        .iter()
        .map(|(_, dense)| dense.len().saturating_sub(1))
        .max()
        .unwrap_or(0);
    // Primitive part in the inner variables, times the gcd of the contents.
    let interpolant_content = content_of(field, interpolant.iter().map(|(_, dense)| &dense[..]));
    if interpolant_content.is_empty() {
        return None;
    }
    let mut result: ModPoly = Vec::new();
    for (index, dense) in interpolant {
        let scaled;
        let coefficient: &[u64] = if interpolant_content.len() == 1 && content_gcd.len() == 1 {
            dense
        } else {
            scaled = field.product(&field.quotient(dense, &interpolant_content), &content_gcd);
            &scaled
        };
        if coefficient.len() > last_dim {
            return None;
        }
        for (power, &value) in coefficient.iter().enumerate() {
            if value != 0 {
                result.push((index * last_dim + power, value));
            }
        }
    }
    let leading_inverse = field.inverse(result.last()?.1);
    for (_, value) in &mut result {
        *value = field.mul(*value, leading_inverse);
    }
    Some((result, interpolant_degree))
}

/// The nonzero coefficients of a dense univariate polynomial as terms.
fn sparse_of(dense: &[u64]) -> ModPoly {
    dense
        .iter()
        .enumerate()
        .filter(|&(_, &coefficient)| coefficient != 0)
        .map(|(power, &coefficient)| (power, coefficient))
        .collect()
}

/// A polynomial with integer coefficients over the variables that occur,
/// as terms `(flat index, coefficient)` in increasing flat index.
struct IntegerImage {
    terms: Vec<(usize, i64)>,
}

/// `poly` times the lcm of its denominators, as machine integers; `None`
/// when a value does not fit an `i64`.
fn integer_terms(poly: &Poly, used: &[usize], strides: &[usize]) -> Option<IntegerImage> {
    let mut denominator_lcm: i64 = 1;
    for coefficient in poly.coefficients() {
        let (_, denominator) = coefficient.small_parts()?;
        let gcd = integer_gcd(denominator_lcm as i128, denominator as i128) as i64;
        denominator_lcm = denominator_lcm.checked_mul(denominator / gcd)?;
    }
    let mut terms = Vec::with_capacity(poly.n_terms());
    for (exponents, coefficient) in poly.terms() {
        let (numerator, denominator) = coefficient.small_parts()?;
        let value = numerator.checked_mul(denominator_lcm / denominator)?;
        let index = used
            .iter()
            .zip(strides)
            .map(|(&variable, &stride)| exponents[variable] as usize * stride)
            .sum();
        terms.push((index, value));
    }
    // Lex-decreasing terms give decreasing flat indices.
    terms.reverse();
    Some(IntegerImage { terms })
}

fn integer_gcd(mut a: i128, mut b: i128) -> i128 {
    (a, b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// True when `dividend` is divisible by `divisor` over Z. The division
/// runs in `i64` when the coefficients allow (native overflow checks) and
/// is redone in `i128` if an `i64` step overflows; an `i128` overflow counts
/// as "not shown".
fn divides(divisor: &[(usize, i128)], dividend: &IntegerImage, dims: &[usize]) -> bool {
    let narrow: Option<Vec<(usize, i64)>> = divisor
        .iter()
        .map(|&(index, value)| i64::try_from(value).ok().map(|value| (index, value)))
        .collect();
    if let Some(narrow) = narrow
        && let Some(answer) = divides_in(&narrow, dividend, dims)
    {
        return answer;
    }
    divides_in(divisor, dividend, dims).unwrap_or(false)
}

/// The integer types [`divides_in`] runs in.
trait CheckedInteger: Copy + PartialEq + From<i64> {
    const ZERO: Self;
    fn checked_rem(self, other: Self) -> Option<Self>;
    fn checked_div(self, other: Self) -> Option<Self>;
    fn checked_mul(self, other: Self) -> Option<Self>;
    fn checked_sub(self, other: Self) -> Option<Self>;
}

macro_rules! checked_integer {
    ($type:ty) => {
        impl CheckedInteger for $type {
            const ZERO: Self = 0;
            fn checked_rem(self, other: Self) -> Option<Self> {
                <$type>::checked_rem(self, other)
            }
            fn checked_div(self, other: Self) -> Option<Self> {
                <$type>::checked_div(self, other)
            }
            fn checked_mul(self, other: Self) -> Option<Self> {
                <$type>::checked_mul(self, other)
            }
            fn checked_sub(self, other: Self) -> Option<Self> {
                <$type>::checked_sub(self, other)
            }
        }
    };
}

checked_integer!(i64);
checked_integer!(i128);

/// Exact division by a dense remainder in the integer type `T`: `Some`
/// answer, or `None` when an intermediate value overflows `T`.
fn divides_in<T: CheckedInteger>(
    divisor: &[(usize, T)],
    dividend: &IntegerImage,
    dims: &[usize],
) -> Option<bool> {
    let size: usize = dims.iter().product();
    let exponents_into = |mut index: usize, exponents: &mut [usize]| {
        for (slot, &dim) in exponents.iter_mut().zip(dims).rev() {
            *slot = index % dim;
            index /= dim;
        }
    };
    let exponents_of = |index: usize| {
        let mut exponents = vec![0usize; dims.len()];
        exponents_into(index, &mut exponents);
        exponents
    };
    let mut exponents = vec![0usize; dims.len()];
    let Some(&(leading_index, leading_value)) = divisor.last() else {
        return Some(false);
    };
    let leading_exponents = exponents_of(leading_index);
    let mut divisor_degrees = vec![0usize; dims.len()];
    for &(index, _) in divisor {
        for (degree, exponent) in divisor_degrees.iter_mut().zip(exponents_of(index)) {
            *degree = (*degree).max(exponent);
        }
    }
    let mut remainder = vec![T::ZERO; size];
    for &(index, value) in &dividend.terms {
        remainder[index] = T::from(value);
    }
    for position in (0..size).rev() {
        let value = remainder[position];
        if value == T::ZERO {
            continue;
        }
        if value.checked_rem(leading_value)? != T::ZERO {
            return Some(false);
        }
        exponents_into(position, &mut exponents);
        for ((&exponent, &leading), (&degree, &dim)) in exponents
            .iter()
            .zip(&leading_exponents)
            .zip(divisor_degrees.iter().zip(dims))
        {
            // The quotient term's exponent must be non-negative, and the
            // product may not leave the dividend's degrees.
            if exponent < leading || exponent - leading + degree >= dim {
                return Some(false);
            }
        }
        let factor = value.checked_div(leading_value)?;
        let shift = position - leading_index;
        for &(index, coefficient) in divisor {
            let slot = &mut remainder[index + shift];
            *slot = slot.checked_sub(factor.checked_mul(coefficient)?)?;
        }
    }
    Some(true)
}

/// The gcd of `a` and `b` (same `n_vars`, both with at least two terms and
/// depending on the same variables) by Brown's modular algorithm, or `None`
/// when the inputs are outside what it handles (see the module doc). The
/// result is primitive with a positive leading coefficient.
pub(crate) fn modular_gcd(a: &Poly, b: &Poly) -> Option<Poly> {
    let n_vars = a.n_vars();
    let used: Vec<usize> = (0..n_vars)
        .filter(|&variable| a.depends_on(variable))
        .collect();
    // The same variables in both (the caller reduces a variable of one
    // input to a content).
    let same_variables =
        (0..n_vars).all(|variable| a.depends_on(variable) == b.depends_on(variable));
    if used.is_empty() || !same_variables {
        return None;
    }
    let dims: Vec<usize> = used
        .iter()
        .map(|&variable| a.degree(variable).max(b.degree(variable)) as usize + 1)
        .collect();
    let mut size = 1usize;
    for &dim in &dims {
        size = size.checked_mul(dim)?;
    }
    if size > MAX_DENSE_SIZE || size > MAX_DENSITY_RATIO * a.n_terms().max(b.n_terms()) {
        return None;
    }
    let mut strides = vec![1usize; dims.len()];
    for index in (0..dims.len().saturating_sub(1)).rev() {
        strides[index] = strides[index + 1] * dims[index + 1];
    }
    let a_integer = integer_terms(a, &used, &strides)?;
    let b_integer = integer_terms(b, &used, &strides)?;
    let a_leading = a_integer.terms.last()?.1;
    let b_leading = b_integer.terms.last()?.1;
    let gamma = integer_gcd(i128::from(a_leading), i128::from(b_leading));
    // Chinese remaindering state: residues modulo `modulus` per flat index.
    let mut modulus: u128 = 1;
    let mut residues: Vec<(usize, u128)> = Vec::new();
    let mut leading_index: Option<usize> = None;
    let mut workspaces: Vec<Workspace> = (0..dims.len()).map(|_| Workspace::default()).collect();
    for &prime in primes() {
        let field = Field::new(prime);
        if a_leading % prime as i64 == 0 || b_leading % prime as i64 == 0 {
            continue;
        }
        let reduce = |image: &IntegerImage| -> ModPoly {
            image
                .terms
                .iter()
                .filter_map(|&(index, value)| {
                    let residue = field.residue_of(value);
                    (residue != 0).then_some((index, residue))
                })
                .collect()
        };
        let Some((mut image, _)) = gcd_modulo_prime(
            field,
            &reduce(&a_integer),
            &reduce(&b_integer),
            &dims,
            None,
            &mut workspaces,
        ) else {
            continue;
        };
        let image_leading = image.last()?.0;
        if image_leading == 0 {
            // A lucky image of degree zero proves the inputs coprime.
            return Some(Poly::one(n_vars));
        }
        match leading_index.map(|current| image_leading.cmp(&current)) {
            Some(Ordering::Greater) => continue,
            Some(Ordering::Less) => {
                modulus = 1;
                residues.clear();
            }
            _ => {}
        }
        leading_index = Some(image_leading);
        let gamma_residue = (gamma % i128::from(prime)) as u64;
        for (_, value) in &mut image {
            *value = field.mul(*value, gamma_residue);
        }
        residues = combine(&residues, modulus, &image, field);
        modulus *= u128::from(prime);
        let candidate = symmetric_primitive(&residues, modulus);
        if divides(&candidate, &a_integer, &dims) && divides(&candidate, &b_integer, &dims) {
            return Some(to_poly(&candidate, &used, &dims, n_vars));
        }
    }
    None
}

/// The Chinese remainder combination of `residues` (modulo `modulus`) with
/// `image` (modulo `field.prime`), per flat index.
fn combine(
    residues: &[(usize, u128)],
    modulus: u128,
    image: &ModPoly,
    field: Field,
) -> Vec<(usize, u128)> {
    let prime = u128::from(field.prime);
    let modulus_inverse = field.inverse((modulus % prime) as u64);
    let mut result = Vec::with_capacity(residues.len().max(image.len()));
    let (mut old, mut new) = (residues.iter().peekable(), image.iter().peekable());
    loop {
        let (index, old_value, new_value) = match (old.peek(), new.peek()) {
            (None, None) => break,
            (Some(&&(i, r)), Some(&&(j, v))) if i == j => {
                old.next();
                new.next();
                (i, r, v)
            }
            (Some(&&(i, r)), Some(&&(j, _))) if i < j => {
                old.next();
                (i, r, 0)
            }
            (Some(&&(i, r)), None) => {
                old.next();
                (i, r, 0)
            }
            (_, Some(&&(j, v))) => {
                new.next();
                (j, 0, v)
            }
        };
        // x = r + M·((v − r)·M⁻¹ mod p)
        let old_modulo_prime = (old_value % prime) as u64;
        let step = field.mul(field.sub(new_value, old_modulo_prime), modulus_inverse);
        let value = old_value + modulus * u128::from(step);
        if value != 0 {
            result.push((index, value));
        }
    }
    result
}

/// Residues to symmetric integers, divided by their content, with a
/// positive leading coefficient.
fn symmetric_primitive(residues: &[(usize, u128)], modulus: u128) -> Vec<(usize, i128)> {
    let half = modulus / 2;
    let mut values: Vec<(usize, i128)> = residues
        .iter()
        .map(|&(index, value)| {
            let signed = if value > half {
                -((modulus - value) as i128)
            } else {
                value as i128
            };
            (index, signed)
        })
        .collect();
    let content = values
        .iter()
        .fold(0i128, |gcd, &(_, value)| integer_gcd(gcd, value));
    let negative = values.last().is_some_and(|&(_, value)| value < 0);
    if content > 1 || negative {
        let divisor = if negative { -content } else { content };
        for (_, value) in &mut values {
            *value /= divisor;
        }
    }
    values
}

/// The candidate as a `Poly` in the original variables. Decreasing flat
/// index is decreasing lex order (the unused variables have exponent 0),
/// so the terms are pushed in order without sorting.
fn to_poly(candidate: &[(usize, i128)], used: &[usize], dims: &[usize], n_vars: usize) -> Poly {
    let mut result = Poly::zero(n_vars);
    let mut exponents = vec![0u32; n_vars];
    for &(mut index, value) in candidate.iter().rev() {
        for (&variable, &dim) in used.iter().zip(dims).rev() {
            exponents[variable] = (index % dim) as u32;
            index /= dim;
        }
        let coefficient = i64::try_from(value)
            .map(Rational::from_i64)
            .unwrap_or_else(|_| Rational::from(num_bigint::BigInt::from(value)));
        result.push_term_unchecked(&exponents, coefficient);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gcd::classical_gcd;
    use crate::poly::tests::{constant, small_poly, xyz};
    use proptest::prelude::*;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

    fn seeded_runner(cases: u32) -> TestRunner {
        TestRunner::new_with_rng(
            Config {
                cases,
                ..Config::default()
            },
            TestRng::from_seed(RngAlgorithm::ChaCha, &[11; 32]),
        )
    }

    #[test]
    fn the_primes_are_the_largest_below_2_31() {
        // 2^31 - 1 is a Mersenne prime; the next primes below it are
        // 2^31 - 19 and 2^31 - 61 (tables of primes just below powers of two).
        assert_eq!(
            &primes()[..3],
            &[2_147_483_647, 2_147_483_629, 2_147_483_587]
        );
        assert!(!is_prime_below_2_32(2_147_483_649)); // 3 · 715827883
        assert!(!is_prime_below_2_32(25_326_001)); // a strong pseudoprime to 2, 3, 5
    }

    #[test]
    fn field_arithmetic_matches_integers() {
        let field = Field::new(101);
        assert_eq!(field.inverse(7), 29); // 7 · 29 = 203 = 2 · 101 + 1
        assert_eq!(field.residue_of(-3), 98);
        // (x + 1)(x + 2) and (x + 1)(x + 3) modulo 101: gcd x + 1.
        assert_eq!(field.gcd(&[2, 3, 1], &[3, 4, 1]), vec![1, 1]);
        assert_eq!(field.quotient(&[2, 3, 1], &[1, 1]), vec![2, 1]);
    }

    #[test]
    fn trial_division_falls_back_to_i128_on_overflow() {
        // (x + 2^62) does not divide x^2 + 1: the second quotient term is
        // −2^62, whose product with 2^62 overflows i64 but not i128.
        let big = 1i64 << 62;
        let dividend = IntegerImage {
            terms: vec![(0, 1), (2, 1)],
        };
        assert_eq!(divides_in(&[(0, big), (1, 1)], &dividend, &[3]), None);
        assert!(!divides(&[(0, i128::from(big)), (1, 1)], &dividend, &[3]));
        // x^2 − 1 = (x − 1)(x + 1), in both widths.
        let difference = IntegerImage {
            terms: vec![(0, -1), (2, 1)],
        };
        assert_eq!(
            divides_in(&[(0, -1i64), (1, 1)], &difference, &[3]),
            Some(true)
        );
        assert!(divides(&[(0, 1i128), (1, 1)], &difference, &[3]));
        assert!(!divides(&[(0, 2i128), (1, 1)], &difference, &[3]));
    }

    #[test]
    fn recovers_the_bench_gcd_and_proves_coprime_pairs() {
        let (x, y, z) = xyz();
        let common = (&(&(&x + &y) + &z) + &constant(1)).pow(5);
        let left = (&(&x - &y) + &constant(2)).pow(3);
        let right = (&(&x + &y.scale(&Rational::from(3))) - &z).pow(3);
        let result = modular_gcd(&(&common * &left), &(&common * &right));
        assert_eq!(result, Some(common.clone()));
        // s³ and (s + 1)²·(x − z) with s = x + y + z are coprime (s + 1 − s = 1).
        let sum = &(&x + &y) + &z;
        let coprime = modular_gcd(&sum.pow(3), &(&(&sum + &constant(1)).pow(2) * &(&x - &z)));
        assert_eq!(coprime, Some(constant(1)));
        // Rational coefficients are cleared first; the gcd is primitive.
        let half = Rational::new(1, 2).unwrap_or_default();
        let scaled = (&x + &y).scale(&half);
        let g = modular_gcd(&(&scaled * &(&x - &z)), &(&(&x + &y) * &(&y + &z)));
        assert_eq!(g, Some(&x + &y));
        // A leading coefficient that is not 1: gcd (2x y + 3)·… .
        let skewed = &(&x * &y).scale(&Rational::from(2)) + &constant(3);
        let g = modular_gcd(&(&skewed * &(&x + &z)), &(&skewed * &(&y - &z).pow(2)));
        assert_eq!(g, Some(skewed));
    }

    #[test]
    fn combines_primes_for_coefficients_beyond_one_prime() {
        let (x, y, z) = xyz();
        // Coefficients 2^40 and 3^25 (about 2^39.6) need two primes below 2^31,
        // and 2^60 · … needs three: the Chinese remaindering must recover them.
        let big = |value: i64| Rational::from(value);
        let g = &(&x.scale(&big(1 << 40)) + &y.scale(&big(847_288_609_443))) + &constant(1);
        let a = &g * &(&x + &z);
        let b = &g * &(&(&y - &z) + &constant(2));
        assert_eq!(modular_gcd(&a, &b), Some(g.clone()));
        let huge = &(&x.scale(&big(1 << 60)) - &y) + &z;
        let a = &huge * &(&x - &constant(1));
        let b = &huge * &(&y + &z);
        assert_eq!(modular_gcd(&a, &b), Some(huge));
    }

    #[test]
    fn declines_inputs_with_different_variables() {
        let (x, y, _) = xyz();
        // x − 1 and (x − 1)(x·y + 1): the second has y, the first does not.
        let a = &x - &constant(1);
        let b = &a * &(&(&x * &y) + &constant(1));
        assert_eq!(modular_gcd(&a, &b), None);
        assert_eq!(modular_gcd(&b, &a), None);
    }

    #[test]
    fn declines_coefficients_beyond_machine_words() {
        let (x, y, _) = xyz();
        let huge = Rational::from(crate::BigInt::from(1u8) << 80);
        let a = &x.scale(&huge) + &y;
        assert_eq!(modular_gcd(&a, &(&x + &y)), None);
    }

    #[test]
    fn gcd_of_multiples_is_a_multiple_of_the_common_factor() {
        let mut runner = seeded_runner(200);
        let strategy = (small_poly(4, 2), small_poly(4, 2), small_poly(3, 2));
        runner
            .run(&strategy, |(a, b, common)| {
                let (left, right) = (&a * &common, &b * &common);
                if let Some(g) = modular_gcd(&left, &right) {
                    prop_assert!(left.is_divisible_by(&g) && right.is_divisible_by(&g));
                    if !common.is_zero() {
                        prop_assert!(g.is_divisible_by(&common), "{g:?} lost {common:?}");
                    }
                }
                Ok(())
            })
            .unwrap();
    }

    /// Random polynomials in three variables with coefficients up to 2²⁴,
    /// so that gcds of their products need several primes.
    fn wide_poly() -> impl Strategy<Value = Poly> {
        prop::collection::vec(
            (
                prop::collection::vec(0..=2u32, 3),
                -(1i64 << 24)..=(1i64 << 24),
            ),
            1..=4,
        )
        .prop_map(|terms| {
            Poly::from_terms(
                3,
                terms
                    .into_iter()
                    .map(|(exponents, value)| (exponents, Rational::from(value)))
                    .collect(),
            )
        })
    }

    #[test]
    fn agrees_with_the_classical_algorithms_on_wide_coefficients() {
        let mut runner = seeded_runner(60);
        let strategy = (wide_poly(), wide_poly(), wide_poly());
        let used = std::cell::Cell::new(0);
        runner
            .run(&strategy, |(a, b, common)| {
                let (left, right) = (&a * &common, &b * &common);
                if let Some(g) = modular_gcd(&left, &right) {
                    prop_assert!(g.is_divisible_by(&common));
                    prop_assert_eq!(g, classical_gcd(&left, &right));
                    used.set(used.get() + 1);
                }
                Ok(())
            })
            .unwrap();
        let used = used.get();
        assert!(used > 10, "modular gcd used for only {used} of 60 pairs");
    }

    #[test]
    fn agrees_with_the_classical_algorithms() {
        let mut runner = seeded_runner(200);
        let strategy = (small_poly(5, 3), small_poly(5, 3), small_poly(3, 2));
        let used = std::cell::Cell::new(0);
        runner
            .run(&strategy, |(a, b, common)| {
                let (left, right) = (&a * &common, &b * &common);
                if let Some(g) = modular_gcd(&left, &right) {
                    prop_assert_eq!(g, classical_gcd(&left, &right));
                    used.set(used.get() + 1);
                }
                Ok(())
            })
            .unwrap();
        // The comparison must not be vacuous (89 of the 200 seeded pairs
        // qualify; the others have a zero, a constant or a variable in one
        // input only).
        let used = used.get();
        assert!(used > 50, "modular gcd used for only {used} of 200 pairs");
    }
}
