//! Integer helpers for root finding: prime factorisation and the list of
//! positive divisors of an integer.
//!
//! Invariant: a divisor list is only returned when it is complete for the
//! factorisation found; callers use the divisors to generate candidates
//! that they verify exactly, so an incomplete factorisation (a composite
//! cofactor that resisted Pollard's rho) can make them miss a candidate but
//! never accept a wrong one.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

/// Trial division is used for primes below this bound.
const TRIAL_DIVISION_BOUND: u64 = 10_000;

/// The positive divisors of `value` (of its absolute value), in increasing
/// order, or `None` when there would be more than `limit` of them. Zero has
/// no divisor list (`None`).
pub(crate) fn positive_divisors(value: &BigInt, limit: usize) -> Option<Vec<BigInt>> {
    let magnitude = value.abs();
    if magnitude.is_zero() {
        return None;
    }
    let factorisation = prime_factorisation(&magnitude);
    let mut count: usize = 1;
    for (_, multiplicity) in &factorisation {
        count = count.checked_mul(*multiplicity as usize + 1)?;
        if count > limit {
            return None;
        }
    }
    let mut divisors = vec![BigInt::one()];
    for (prime, multiplicity) in &factorisation {
        let mut extended = Vec::with_capacity(divisors.len() * (*multiplicity as usize + 1));
        for divisor in &divisors {
            let mut power = divisor.clone();
            extended.push(power.clone());
            for _ in 0..*multiplicity {
                power *= prime;
                extended.push(power.clone());
            }
        }
        divisors = extended;
    }
    divisors.sort();
    Some(divisors)
}

/// Prime factors with multiplicities of a positive integer: trial division
/// by small numbers, then Pollard's rho with Brent's cycle detection
/// (Brent 1980) and a Miller–Rabin test (Miller 1976, Rabin 1980) on what
/// remains. A cofactor that resists factoring is reported as if prime.
fn prime_factorisation(value: &BigInt) -> Vec<(BigInt, u32)> {
    let mut factors: Vec<(BigInt, u32)> = Vec::new();
    let mut remaining = value.clone();
    let mut trial: u64 = 2;
    while trial < TRIAL_DIVISION_BOUND {
        let divisor = BigInt::from(trial);
        if &divisor * &divisor > remaining {
            break;
        }
        let mut multiplicity = 0;
        while (&remaining % &divisor).is_zero() {
            remaining /= &divisor;
            multiplicity += 1;
        }
        if multiplicity > 0 {
            factors.push((divisor, multiplicity));
        }
        trial += if trial == 2 { 1 } else { 2 };
    }
    let mut pending = Vec::new();
    if remaining > BigInt::one() {
        pending.push(remaining);
    }
    while let Some(candidate) = pending.pop() {
        if candidate.is_one() {
            continue;
        }
        if is_probable_prime(&candidate) {
            add_prime(&mut factors, candidate);
            continue;
        }
        match pollard_brent_rho(&candidate) {
            Some(divisor) => {
                let cofactor = &candidate / &divisor;
                pending.push(divisor);
                pending.push(cofactor);
            }
            None => add_prime(&mut factors, candidate),
        }
    }
    factors.sort();
    factors
}

fn add_prime(factors: &mut Vec<(BigInt, u32)>, prime: BigInt) {
    match factors.iter_mut().find(|(existing, _)| *existing == prime) {
        Some((_, multiplicity)) => *multiplicity += 1,
        None => factors.push((prime, 1)),
    }
}

/// Miller–Rabin with the first twelve prime bases: deterministic below
/// 3.3·10^24 and a strong probable-prime test above.
fn is_probable_prime(value: &BigInt) -> bool {
    let two = BigInt::from(2);
    if value < &two {
        return false;
    }
    const BASES: [u32; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    for base in BASES {
        let base = BigInt::from(base);
        if value == &base {
            return true;
        }
        if (value % &base).is_zero() {
            return false;
        }
    }
    let value_minus_one = value - BigInt::one();
    let mut odd_part = value_minus_one.clone();
    let mut twos = 0u32;
    while odd_part.is_even() {
        odd_part >>= 1;
        twos += 1;
    }
    'bases: for base in BASES {
        let mut power = BigInt::from(base).modpow(&odd_part, value);
        if power.is_one() || power == value_minus_one {
            continue;
        }
        for _ in 1..twos {
            power = (&power * &power) % value;
            if power == value_minus_one {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

/// A nontrivial divisor of the composite `value`, by Pollard's rho with
/// Brent's improvement, trying a few polynomial constants; `None` if the
/// iteration budget runs out.
fn pollard_brent_rho(value: &BigInt) -> Option<BigInt> {
    if value.is_even() {
        return Some(BigInt::from(2));
    }
    let iteration_budget: u64 = 200_000;
    for constant in 1u32..8 {
        let constant = BigInt::from(constant);
        let step = |x: &BigInt| (x * x + &constant) % value;
        let mut tortoise = BigInt::from(2);
        let mut hare = tortoise.clone();
        let mut power: u64 = 1;
        let mut cycle_length: u64 = 0;
        let mut iterations: u64 = 0;
        loop {
            if cycle_length == power {
                tortoise = hare.clone();
                power *= 2;
                cycle_length = 0;
            }
            hare = step(&hare);
            cycle_length += 1;
            iterations += 1;
            let divisor = (&hare - &tortoise).abs().gcd(value);
            if divisor == *value {
                break;
            }
            if !divisor.is_one() {
                return Some(divisor);
            }
            if iterations > iteration_budget {
                return None;
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::ToPrimitive;

    fn to_u64(value: &BigInt) -> u64 {
        value.to_u64().unwrap_or(u64::MAX)
    }

    #[test]
    fn divisors_of_small_numbers() {
        let divisors = positive_divisors(&BigInt::from(-360), 1000).unwrap();
        assert_eq!(divisors.len(), 24);
        assert_eq!(to_u64(&divisors[23]), 360);
        assert_eq!(positive_divisors(&BigInt::from(1), 10).unwrap().len(), 1);
        assert_eq!(positive_divisors(&BigInt::zero(), 10), None);
        assert_eq!(positive_divisors(&BigInt::from(720_720), 10), None);
    }

    #[test]
    fn factorisation_beyond_trial_division() {
        // 1000003 * 1000033 * 2^3: the large primes need Pollard's rho.
        let value = BigInt::from(1_000_003u64) * BigInt::from(1_000_033u64) * BigInt::from(8);
        let factors = prime_factorisation(&value);
        let primes: Vec<(u64, u32)> = factors.iter().map(|(p, m)| (to_u64(p), *m)).collect();
        assert_eq!(primes, vec![(2, 3), (1_000_003, 1), (1_000_033, 1)]);
        let large_prime: BigInt = "170141183460469231731687303715884105727".parse().unwrap();
        assert!(is_probable_prime(&large_prime));
        assert!(!is_probable_prime(&(&large_prime * BigInt::from(3))));
        assert!(!is_probable_prime(&BigInt::from(3_215_031_751u64)));
    }
}
