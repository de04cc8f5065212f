//! Polynomials of low degree in one variable, as monomial coefficients: for quantities along a
//! step's dense output, and to expand an interpolant's weight formulas once.

use std::ops::{Add, Mul, Sub};

/// How many coefficients a polynomial holds: degree at most 4, that of the Tsitouras 5(4)
/// interpolant (a higher-order dense output needs more).
pub const TERMS: usize = 5;

/// p(s) = Σ c[j] s^j.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Poly(pub [f64; TERMS]);

impl Poly {
    /// The polynomial s.
    pub const S: Poly = {
        let mut c = [0.0; TERMS];
        c[1] = 1.0;
        Poly(c)
    };

    /// p(s) by Horner's rule.
    pub fn value(&self, s: f64) -> f64 {
        let (last, rest) = (self.0[TERMS - 1], &self.0[..TERMS - 1]);
        rest.iter().rev().fold(last, |acc, c| acc * s + c)
    }

    /// p'(s) by Horner's rule.
    pub fn slope(&self, s: f64) -> f64 {
        let last = (TERMS - 1) as f64 * self.0[TERMS - 1];
        (1..TERMS - 1)
            .rev()
            .fold(last, |acc, j| acc * s + j as f64 * self.0[j])
    }

    /// p's coefficients in the Bernstein basis of degree 4 on [0, 1]: p(s) = Σ β_j C(4, j)
    /// s^j (1 − s)^(4−j), so that p lies between the least and the largest β_j there (the
    /// convex hull property), with a margin for their rounding (a few ulps of Σ |c_j|, and
    /// the smallest normal number).
    fn bernstein(&self) -> ([f64; TERMS], f64) {
        self.bernstein_with(self.coarse_bound())
    }

    /// [`Poly::bernstein`] given Σ |c_j| ([`Poly::coarse_bound`]).
    #[inline]
    fn bernstein_with(&self, sum: f64) -> ([f64; TERMS], f64) {
        let [c0, c1, c2, c3, c4] = self.0;
        let beta = [
            c0,
            c0 + 0.25 * c1,
            c0 + 0.5 * c1 + c2 / 6.0,
            c0 + 0.75 * c1 + 0.5 * c2 + 0.25 * c3,
            c0 + c1 + c2 + c3 + c4,
        ];
        // Relative to the coefficients, and at least the smallest normal number (where they
        // are subnormal, their rounding is absolute).
        let margin = 16.0 * f64::EPSILON * sum + f64::MIN_POSITIVE;
        (beta, margin)
    }

    /// A lower bound of |p(s)| for s in [0, 1]: the least |β_j| less the margin where all
    /// Bernstein coefficients have one sign (negative when they do not).
    pub fn lower_bound(&self) -> f64 {
        self.bounds().0
    }

    /// ([`Poly::lower_bound`], [`Poly::bound`]) from one set of Bernstein coefficients.
    pub fn bounds(&self) -> (f64, f64) {
        self.bounds_with(self.coarse_bound())
    }

    /// [`Poly::bounds`] given Σ |c_j| ([`Poly::coarse_bound`], made already).
    #[inline]
    pub fn bounds_with(&self, sum: f64) -> (f64, f64) {
        let (beta, margin) = self.bernstein_with(sum);
        let (lo, hi) = beta
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), b| {
                (lo.min(*b), hi.max(*b))
            });
        let lower = if lo > 0.0 {
            lo - margin
        } else if hi < 0.0 {
            -hi - margin
        } else {
            -1.0
        };
        (lower, hi.max(-lo) + margin)
    }

    /// A coarser bound of |p(s)| for s in [0, 1], cheaper: Σ |c_j|.
    pub fn coarse_bound(&self) -> f64 {
        self.0.iter().map(|c| c.abs()).sum()
    }

    /// A bound of |p(s)| for s in [0, 1]: the largest |β_j| and the margin (never above
    /// Σ |c_j|, up to the margin).
    pub fn bound(&self) -> f64 {
        let (beta, margin) = self.bernstein();
        beta.iter().fold(0.0, |m: f64, b| m.max(b.abs())) + margin
    }

    /// self += k · q, in place.
    pub fn add_scaled(&mut self, k: f64, q: &Poly) {
        for (x, y) in self.0.iter_mut().zip(&q.0) {
            *x += k * y;
        }
    }

    /// The root of p between `a` and `b`, where p changes sign (or is zero at an end), to
    /// within `tol`: Newton's method kept inside a bracket (a step out of it bisects; a step
    /// shorter than the tolerance is lengthened to it, so that the bracket closes from both
    /// sides). Returns the end of the final bracket on b's side (where p has the sign of
    /// p(b)), or a point where p is zero.
    pub fn root(&self, mut a: f64, mut b: f64, tol: f64) -> f64 {
        let d = self.derivative();
        let (pa, pb) = (self.value(a), self.value(b));
        if pb == 0.0 || pa == 0.0 {
            return if pb == 0.0 { b } else { a };
        }
        let positive_at_b = pb > 0.0;
        let mut x = a - pa * (b - a) / (pb - pa);
        for _ in 0..100 {
            if !(x > a.min(b) && x < a.max(b)) {
                x = 0.5 * (a + b);
            }
            let px = self.value(x);
            if px == 0.0 {
                return x;
            }
            if (px > 0.0) == positive_at_b {
                b = x;
            } else {
                a = x;
            }
            if (b - a).abs() <= tol {
                break;
            }
            let step = px / d.value(x);
            x -= if step.abs() < 0.5 * tol {
                (0.5 * tol).copysign(step)
            } else {
                step
            };
        }
        b
    }

    /// p'(s) as a polynomial.
    pub fn derivative(&self) -> Poly {
        let mut c = [0.0; TERMS];
        for j in 1..TERMS {
            c[j - 1] = j as f64 * self.0[j];
        }
        Poly(c)
    }
}

impl Mul for Poly {
    type Output = Poly;
    /// The product; panics if its degree exceeds what a Poly holds.
    fn mul(self, o: Poly) -> Poly {
        let mut c = [0.0; TERMS];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in o.0.iter().enumerate() {
                if *a != 0.0 && *b != 0.0 {
                    c[i + j] += a * b;
                }
            }
        }
        Poly(c)
    }
}
impl Mul<Poly> for f64 {
    type Output = Poly;
    fn mul(self, o: Poly) -> Poly {
        Poly(o.0.map(|c| self * c))
    }
}
impl Sub for Poly {
    type Output = Poly;
    fn sub(self, o: Poly) -> Poly {
        let mut c = self.0;
        for (x, y) in c.iter_mut().zip(o.0) {
            *x -= y;
        }
        Poly(c)
    }
}
impl Add for Poly {
    type Output = Poly;
    fn add(self, o: Poly) -> Poly {
        let mut c = self.0;
        for (x, y) in c.iter_mut().zip(o.0) {
            *x += y;
        }
        Poly(c)
    }
}
impl Sub<f64> for Poly {
    type Output = Poly;
    fn sub(mut self, k: f64) -> Poly {
        self.0[0] -= k;
        self
    }
}
impl Add<f64> for Poly {
    type Output = Poly;
    fn add(mut self, k: f64) -> Poly {
        self.0[0] += k;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Uniform numbers in [0, 1) from a linear congruential generator seeded with `seed`.
    fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn products_values_and_slopes() {
        // (s - 1)(s + 2) = s² + s - 2
        let p = (Poly::S - 1.0) * (Poly::S + 2.0);
        assert_eq!(&p.0[..4], &[-2.0, 1.0, 1.0, 0.0]);
        assert_eq!(p.value(3.0), 10.0);
        assert_eq!(p.slope(3.0), 7.0);
        assert_eq!(p.derivative().value(3.0), 7.0);
        assert_eq!((2.0 * p - p).value(0.5), p.value(0.5));
    }

    /// The bounds of |p| on [0, 1] hold at 10,001 points of random quartics and are not looser
    /// than the monomial ones (Σ |c_j|, |c_0| − Σ_{j≥1} |c_j|); the upper one is within a
    /// factor 3 of the sampled largest |p|, on average within 15 % (Σ |c_j|: about 2.4).
    #[test]
    fn bounds_enclose_the_polynomial() {
        let mut uniform = uniform(11);
        let (mut worst, mut mean_b, mut mean_sum) = (0.0f64, 0.0, 0.0);
        for n in 0..2000 {
            let scale = if n % 2 == 0 { 1e-6 } else { 3e3 };
            let p = Poly([(); TERMS].map(|_| scale * (uniform() - 0.5)));
            // A third of them offset so that |p| keeps away from zero.
            let p = if n % 3 == 0 { p + 2.0 * scale } else { p };
            let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
            for i in 0..=10_000 {
                let v = p.value(i as f64 / 10_000.0).abs();
                (lo, hi) = (lo.min(v), hi.max(v));
            }
            let sum: f64 = p.0.iter().map(|c| c.abs()).sum();
            let (b, l) = (p.bound(), p.lower_bound());
            assert_eq!(p.bounds(), (l, b), "{p:?}: one pass, the same bounds");
            assert!(
                b >= hi && b <= sum * (1.0 + 1e-12),
                "{p:?}: {b} vs {hi}, {sum}"
            );
            assert!(l <= lo, "{p:?}: {l} vs {lo}");
            let monomial = p.0[0].abs() - (sum - p.0[0].abs());
            assert!(monomial <= 0.0 || l >= monomial - 1e-12 * sum, "{p:?}: {l}");
            (worst, mean_b, mean_sum) = (worst.max(b / hi), mean_b + b / hi, mean_sum + sum / hi);
        }
        // Subnormal coefficients, k_j times the least subnormal for small integers k_j (their
        // rounding is absolute): the bounds enclose |p|, taken exactly on the integers.
        let tiny = 5e-324;
        for _ in 0..5000 {
            let k = [(); TERMS].map(|_| (40.0 * (uniform() - 0.5)).round());
            let p = Poly(k.map(|k| k * tiny));
            let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
            for i in 0..=1000 {
                let v = Poly(k).value(i as f64 / 1000.0).abs();
                (lo, hi) = (lo.min(v), hi.max(v));
            }
            assert!(
                p.bound() / tiny >= hi,
                "{k:?}: {} vs {hi}",
                p.bound() / tiny
            );
            assert!(
                p.lower_bound() / tiny <= lo,
                "{k:?}: {} vs {lo}",
                p.lower_bound() / tiny
            );
        }
        let (mean_b, mean_sum) = (mean_b / 2000.0, mean_sum / 2000.0);
        println!(
            "bound / largest |p|: worst {worst:.3}, mean {mean_b:.3} (monomial {mean_sum:.3})"
        );
        assert!(worst <= 3.0 && mean_b <= 1.15, "{worst} {mean_b}");
        assert!(mean_b <= 0.8 * mean_sum, "{mean_b} vs {mean_sum}");
    }

    /// Roots of (s − r)·q(s), q without a root in [0, 1], found to the tolerance with the
    /// bracket's end on b's side, for brackets either way round and of either sign.
    #[test]
    fn roots_inside_a_bracket() {
        let mut uniform = uniform(7);
        for _ in 0..2000 {
            let r = 0.01 + 0.98 * uniform();
            // q = c0 + c1 s + c2 s² + c3 s³ with c0 > |c1| + |c2| + |c3|: no root in [0, 1].
            let (c1, c2, c3) = (uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
            let q = Poly([1.6 + uniform(), c1, c2, c3, 0.0]);
            let scale = if uniform() < 0.5 { -3.0 } else { 0.2 };
            let p = scale * ((Poly::S - r) * q);
            let tol = 1e-12;
            for (a, b) in [(0.0, 1.0), (1.0, 0.0), (r - 0.3 * uniform(), r + 0.01)] {
                let x = p.root(a, b, tol);
                assert!((x - r).abs() <= tol, "{x} vs {r}");
                let px = p.value(x);
                assert!(px == 0.0 || (px > 0.0) == (p.value(b) > 0.0), "{x}: {px}");
            }
        }
    }
}
