//! Planar kinematics of points and bodies in terms of the generalized coordinates
//! [eq:kinematics], in the frame of [eq:frame] (x forward, y up, angles nose-up).
//!
//! A point carries its position r(q), its position Jacobian J = ∂r/∂q and its bias
//! acceleration J̇q̇ (the acceleration it has when q̈ = 0). Points are composed: a point at
//! distance d along a direction of angle θ from another point, with θ and d linear in q.
//! The mass matrix and the generalized forces are then assembled from these (dynamics.rs),
//! so a new body or coordinate needs only a new point here.

use nalgebra::{Matrix2x4, RowVector4, Vector2, Vector4};

/// Number of generalized coordinates: y_p, φ_p, φ_v, x_r.
pub const DOF: usize = 4;
/// Generalized coordinate indices.
pub const Y_P: usize = 0;
pub const PHI_P: usize = 1;
pub const PHI_V: usize = 2;
pub const X_R: usize = 3;

pub type Row = RowVector4<f64>;
pub type Jacobian = Matrix2x4<f64>;

/// 1/n! for n up to 17 (exact factorials: 17! < 2⁵³).
const fn inverse_factorial(n: u32) -> f64 {
    let mut f = 1.0;
    let mut k = 2;
    while k <= n {
        f *= k as f64;
        k += 1;
    }
    1.0 / f
}

/// The Taylor coefficients of sin x / x in z = x²: (−1)ᵏ/(2k+1)!.
const SIN_TERMS: [f64; 9] = {
    let mut c = [0.0; 9];
    let mut k = 0;
    while k < c.len() {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        c[k] = sign * inverse_factorial(2 * k as u32 + 1);
        k += 1;
    }
    c
};

/// (sin x, cos x): the sine by its Taylor series to x¹⁷ for |x| ≤ 1/2 (the stand's pitch in
/// any launch: the terms left out are below 2e-20 of the result there), the cosine as
/// √(1 − sin² x) (positive there), each within an ulp or two of the library's; by the
/// library beyond. The derivative after the exit takes the stand's pitch six times a step,
/// where the library's general sincos costs about three times as much. Nearer zero fewer
/// terms do: to x¹¹ below 1/4, to x⁷ below 1/64, each leaving out terms below 1e-17 of the
/// result.
#[inline(never)] // one copy for every caller (inlined, it tips the solver's inlining)
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() > 0.5 {
        return x.sin_cos();
    }
    let s = if x.abs() <= 1.0 / 64.0 {
        sine::<4>(x)
    } else if x.abs() <= 0.25 {
        sine::<6>(x)
    } else {
        sine::<{ SIN_TERMS.len() }>(x)
    };
    // cos x > 0 here: √(1 − sin² x), one rounding of 1 − s² (below 1e-16 of it) and one of
    // the root, where the cosine's series takes as many terms as the sine's.
    (s, (1.0 - s * s).sqrt())
}

/// sin x from the first S terms of its series.
#[inline(always)]
fn sine<const S: usize>(x: f64) -> f64 {
    let z = x * x;
    x * SIN_TERMS[..S].iter().rev().fold(0.0, |acc, c| acc * z + c)
}

/// The row that selects generalized coordinate `i`.
pub fn unit_row(i: usize) -> Row {
    let mut r = Row::zeros();
    r[i] = 1.0;
    r
}

/// Unit vector at angle `theta` from the x axis.
pub fn direction(theta: f64) -> Vector2<f64> {
    let (sin, cos) = theta.sin_cos();
    Vector2::new(cos, sin)
}

/// A point's position, its Jacobian with respect to q, and its bias acceleration J̇q̇
/// [eq:point-jacobian].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointKin {
    pub r: Vector2<f64>,
    pub jac: Jacobian,
    pub bias: Vector2<f64>,
}

impl PointKin {
    /// A point whose coordinates are r = r0 + A q, A constant (so no bias acceleration).
    pub fn linear(r0: Vector2<f64>, jac: Jacobian, q: &Vector4<f64>) -> Self {
        Self {
            r: r0 + jac * q,
            jac,
            bias: Vector2::zeros(),
        }
    }

    /// The point at distance `dist` along the direction of angle `theta` from `self`, where
    /// the angle is a constant plus coordinate `theta_coord`, and the distance a constant,
    /// plus coordinate `dist_coord` if given (a slider).
    pub fn along(
        &self,
        theta: f64,
        theta_coord: usize,
        dist: f64,
        dist_coord: Option<usize>,
        qd: &Vector4<f64>,
    ) -> Self {
        let u = direction(theta);
        let n = Vector2::new(-u.y, u.x);
        let theta_dot = qd[theta_coord];
        let dist_dot = dist_coord.map_or(0.0, |j| qd[j]);
        let mut jac = self.jac;
        let mut col = jac.column_mut(theta_coord);
        col += dist * n;
        if let Some(j) = dist_coord {
            let mut col = jac.column_mut(j);
            col += u;
        }
        Self {
            r: self.r + dist * u,
            jac,
            bias: self.bias + (2.0 * dist_dot * theta_dot) * n - (dist * theta_dot * theta_dot) * u,
        }
    }
}

/// A rigid body: mass and pitch inertia about its centre of mass, the centre's kinematics,
/// and the coordinate that is its pitch angle (plus a constant), so ω = q̇[ang].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    pub mass: f64,
    pub inertia: f64,
    pub com: PointKin,
    pub ang: usize,
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_series_sine_and_cosine_are_the_librarys_to_two_ulps() {
        // Against the library's sin and cos (an independent implementation), on a fine grid
        // of the series' range and across each of its edges (the shortest series below 1/64,
        // the middle one to 1/4, the longest to 1/2, the library beyond).
        for i in -60_000..=60_000 {
            let x = i as f64 * 1e-5;
            let (s, c) = super::sin_cos(x);
            let ulp = |v: f64| f64::EPSILON * v.abs().max(f64::MIN_POSITIVE);
            assert!(
                (s - x.sin()).abs() <= 2.0 * ulp(x.sin()),
                "sin {x}: {s} vs {}",
                x.sin()
            );
            assert!(
                (c - x.cos()).abs() <= 2.0 * ulp(x.cos()),
                "cos {x}: {c} vs {}",
                x.cos()
            );
        }
    }
}
