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
        self.0.iter().rev().fold(0.0, |acc, c| acc * s + c)
    }

    /// p'(s) by Horner's rule.
    pub fn slope(&self, s: f64) -> f64 {
        (1..TERMS)
            .rev()
            .fold(0.0, |acc, j| acc * s + j as f64 * self.0[j])
    }

    /// A lower bound of |p(s)| for s in [0, 1]: |c[0]| − Σ_{j≥1} |c[j]| (negative when none).
    pub fn lower_bound(&self) -> f64 {
        self.0[0].abs() - self.0[1..].iter().map(|c| c.abs()).sum::<f64>()
    }

    /// A bound of |p(s)| for s in [0, 1]: Σ |c[j]|.
    pub fn bound(&self) -> f64 {
        self.0.iter().map(|c| c.abs()).sum()
    }

    /// self += k · q, in place.
    pub fn add_scaled(&mut self, k: f64, q: &Poly) {
        for (x, y) in self.0.iter_mut().zip(&q.0) {
            *x += k * y;
        }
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
}
