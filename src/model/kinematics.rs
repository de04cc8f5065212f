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
