//! Mass matrix and generalized forces, assembled from the bodies' Jacobians
//! (d'Alembert/Lagrange: M = Σ m JᵀJ + I aᵀa, f = Σ Jᵀ(F − m J̇q̇) − Σ ∇λᵀ S) [eq:assembly].
//! This is Lagrange's equations [eq:lagrange] of the kinetic energy [eq:kinetic-energy], the
//! potential energy [eq:potential-energy] and the dissipation [eq:dissipation], with the mass
//! and inertia of the missile frozen at each instant [eq:frozen-mass]; tests/physics.rs checks
//! the assembly against the expanded entries [eq:mass-matrix] and [eq:rhs].

use nalgebra::{Matrix3, Matrix4, Vector2, Vector3, Vector4};

use super::kinematics::{unit_row, Body, Jacobian, PointKin, Row, PHI_P, PHI_V, X_R, Y_P};
use super::schedule::{Instant, MotorState};
use super::{Inputs, Model, Phase, State};

/// A linear spring-damper whose deflection is λ = λ0 + ∇λ·q − offset [eq:deflections].
#[derive(Clone, Copy, Debug)]
pub struct SpringDamper {
    pub k: f64,
    pub c: f64,
    pub grad: Row,
    pub lambda0: f64,
    pub offset: f64,
    pub offset_rate: f64,
}

impl SpringDamper {
    pub fn deflection(&self, q: &Vector4<f64>) -> f64 {
        self.lambda0 + self.grad.dot(&q.transpose()) - self.offset
    }
    pub fn rate(&self, qd: &Vector4<f64>) -> f64 {
        self.grad.dot(&qd.transpose()) - self.offset_rate
    }
    /// S = kλ + cλ̇, the force (or moment) the element carries; positive in tension.
    pub fn force(&self, q: &Vector4<f64>, qd: &Vector4<f64>) -> f64 {
        self.k * self.deflection(q) + self.c * self.rate(qd)
    }
}

/// Everything the equations need at one instant: bodies, elements, thrust.
#[derive(Clone, Copy, Debug)]
pub struct Configuration {
    /// Stand, sight, missile (the missile has zero mass once it has left the tube).
    pub bodies: [Body; 3],
    /// Front leg, rear leg, hinge torsion.
    pub elements: [SpringDamper; 3],
    pub motor: MotorState,
    /// Unit vector along the tube axis.
    pub axis: Vector2<f64>,
    /// Jacobian of the material point of the tube that coincides with the missile's centre
    /// of mass.
    pub tube_jac: Jacobian,
}

/// M q̈ = f, before any coordinate is frozen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Equations {
    pub mass: Matrix4<f64>,
    pub force: Vector4<f64>,
}

impl Equations {
    /// Solves with coordinate `frozen` held (its acceleration is zero). None if M is not
    /// positive definite (which a valid parameter set never gives).
    pub fn solve(&self, frozen: Option<usize>) -> Option<Vector4<f64>> {
        let Some(i) = frozen else {
            return self.mass.cholesky().map(|c| c.solve(&self.force));
        };
        // The three free coordinates alone: a 3×3 system.
        let free: [usize; 3] = std::array::from_fn(|k| if k < i { k } else { k + 1 });
        let m = Matrix3::from_fn(|r, c| self.mass[(free[r], free[c])]);
        let f = Vector3::from_fn(|r, _| self.force[free[r]]);
        let x = m.cholesky()?.solve(&f);
        let mut out = Vector4::zeros();
        for (k, &j) in free.iter().enumerate() {
            out[j] = x[k];
        }
        Some(out)
    }
}

/// Generalized accelerations and the stop reaction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accelerations {
    pub qdd: Vector4<f64>,
    /// Reaction of the rear stop on the missile along +axis (held phase only, else 0).
    pub stop_reaction: f64,
}

pub fn split(x: &State) -> (Vector4<f64>, Vector4<f64>) {
    (x.fixed_rows::<4>(0).into(), x.fixed_rows::<4>(4).into())
}

impl Model {
    /// Bodies, spring-dampers and thrust at time `t` (with the thrust-law piece it carries)
    /// in state `x`.
    #[inline]
    pub fn configuration(
        &self,
        t: impl Into<Instant>,
        x: &State,
        phase: Phase,
        inp: &Inputs,
    ) -> Configuration {
        let p = &self.params;
        let (q, qd) = split(x);
        let stand = PointKin::linear(Vector2::zeros(), Vector2::new(0.0, 1.0) * unit_row(Y_P), &q);
        // S_v: h_v along the stand's up axis, angle φ_p + π/2.
        let hinge = stand.along(
            q[PHI_P] + std::f64::consts::FRAC_PI_2,
            PHI_P,
            p.sight_h,
            None,
            &qd,
        );
        // The missile, and the tube's material point at S_r: it moves with the tube but does
        // not slide, so its Jacobian is the missile's without the sliding column (∂r_r/∂x_r = e).
        // After the exit there is no missile: nothing to compute.
        let (missile, axis, tube_jac, motor) = if phase.carries_missile() {
            let psi = p.elevation + q[PHI_V];
            let missile = hinge.along(psi, PHI_V, q[X_R], Some(X_R), &qd);
            let axis = Vector2::new(missile.jac[(0, X_R)], missile.jac[(1, X_R)]);
            let tube_jac = missile.jac - axis * unit_row(X_R);
            (missile, axis, tube_jac, self.schedule.motor(t))
        } else {
            let none = MotorState {
                thrust: 0.0,
                mass: 0.0,
                inertia: 0.0,
            };
            (hinge, Vector2::zeros(), Jacobian::zeros(), none)
        };
        let leg = |k, c, grad: Row, lambda0, offset, offset_rate| SpringDamper {
            k,
            c,
            grad,
            lambda0,
            offset,
            offset_rate,
        };
        Configuration {
            bodies: [
                Body {
                    mass: p.stand_m,
                    inertia: p.stand_j,
                    com: stand,
                    ang: PHI_P,
                },
                Body {
                    mass: p.sight_m,
                    inertia: p.sight_j,
                    com: hinge,
                    ang: PHI_V,
                },
                Body {
                    mass: motor.mass,
                    inertia: motor.inertia,
                    com: missile,
                    ang: PHI_V,
                },
            ],
            elements: [
                leg(
                    p.legs_k1,
                    p.legs_c1,
                    unit_row(Y_P) + p.legs_l1 * unit_row(PHI_P),
                    self.preload.lambda11,
                    inp.y1,
                    inp.v1,
                ),
                leg(
                    p.legs_k2,
                    p.legs_c2,
                    unit_row(Y_P) - p.legs_l2 * unit_row(PHI_P),
                    self.preload.lambda12,
                    inp.y2,
                    inp.v2,
                ),
                leg(
                    p.sight_k,
                    p.sight_c,
                    unit_row(PHI_V) - unit_row(PHI_P),
                    self.preload.lambda31,
                    0.0,
                    0.0,
                ),
            ],
            motor,
            axis,
            tube_jac,
        }
    }

    /// Assembles M and f from the configuration.
    #[inline]
    pub fn equations_of(&self, c: &Configuration, x: &State) -> Equations {
        let (q, qd) = split(x);
        let gravity = Vector2::new(0.0, -self.params.g);
        let mut mass = Matrix4::zeros();
        let mut force = Vector4::zeros();
        // M = Σ_bodies m JᵀJ (on and above the diagonal, then mirrored, so M is exactly
        // symmetric) plus each body's inertia on its angle's diagonal entry. A body without
        // mass (the missile after the exit) contributes nothing.
        for b in &c.bodies {
            if b.mass == 0.0 {
                continue;
            }
            let jac = &b.com.jac;
            for i in 0..4 {
                for j in i..4 {
                    mass[(i, j)] +=
                        b.mass * (jac[(0, i)] * jac[(0, j)] + jac[(1, i)] * jac[(1, j)]);
                }
            }
            mass[(b.ang, b.ang)] += b.inertia;
            force += jac.transpose() * (b.mass * (gravity - b.com.bias));
        }
        for i in 0..4 {
            for j in 0..i {
                mass[(i, j)] = mass[(j, i)];
            }
        }
        for e in &c.elements {
            force -= e.grad.transpose() * e.force(&q, &qd);
        }
        // +P e on the missile at S_r, −ρ P e on the tube point coinciding with S_r
        // [eq:thrust-force].
        if c.motor.thrust != 0.0 {
            let thrust = c.motor.thrust * c.axis;
            let missile = &c.bodies[2].com;
            force += missile.jac.transpose() * thrust
                - c.tube_jac.transpose() * (self.params.recoil * thrust);
        }
        Equations { mass, force }
    }

    pub fn equations(
        &self,
        t: impl Into<Instant>,
        x: &State,
        phase: Phase,
        inp: &Inputs,
    ) -> Equations {
        self.equations_of(&self.configuration(t, x, phase, inp), x)
    }

    /// q̈ in the given phase, and the stop reaction R = M₄·q̈ − f₄ while held [eq:held]. In the
    /// tube all four coordinates are free [eq:in-tube]; after the exit the missile has no mass
    /// (see `configuration`) and x_r is frozen [eq:exited].
    #[inline]
    pub fn accelerations(
        &self,
        t: impl Into<Instant>,
        x: &State,
        phase: Phase,
        inp: &Inputs,
    ) -> Option<Accelerations> {
        if phase == Phase::Exited {
            return Some(Accelerations {
                qdd: self.exited_accelerations(x, inp)?,
                stop_reaction: 0.0,
            });
        }
        self.accelerations_in_tube(t.into(), x, phase, inp)
    }

    /// [`Model::accelerations`] before the exit, from the equations in closed form.
    fn accelerations_in_tube(
        &self,
        t: Instant,
        x: &State,
        phase: Phase,
        inp: &Inputs,
    ) -> Option<Accelerations> {
        let (motor, trig) = (self.schedule.motor(t), super::kinematics::sin_cos(x[PHI_P]));
        let (eq, _) = self.tube_equations(x, inp, motor, trig);
        let frozen = phase.frozen();
        let qdd = eq.solve(frozen)?;
        let stop_reaction = if phase == Phase::Held {
            eq.mass.row(X_R).dot(&qdd.transpose()) - eq.force[X_R]
        } else {
            0.0
        };
        Some(Accelerations { qdd, stop_reaction })
    }

    /// M and f while the missile is on the tube (on its stop or in the tube), in closed form:
    /// the entries of [eq:mass-matrix] and [eq:rhs] with the thrust of [eq:thrust-force], the
    /// assembly of `equations_of` for stand, sight and missile written out (ψ = θ₀ + φ_v, δ =
    /// ψ − φ_p; S₁, S₂, S₃ the element forces), with the motor's state `motor` at the time
    /// and `(sp, cp)` the sine and cosine of φ_p; and the element forces (for the outputs).
    /// tests/physics.rs holds it to the assembly.
    pub fn tube_equations(
        &self,
        x: &State,
        inp: &Inputs,
        motor: MotorState,
        (sp, cp): (f64, f64),
    ) -> (Equations, [f64; 3]) {
        let p = &self.params;
        let (phi_v, x_r) = (x[PHI_V], x[X_R]);
        let (w, w_v, v_r) = (x[4 + PHI_P], x[4 + PHI_V], x[4 + X_R]);
        let (spsi, cpsi) = (p.elevation + phi_v).sin_cos();
        let (sd, cd) = (spsi * cp - cpsi * sp, cpsi * cp + spsi * sp);
        let (m_r, h, g) = (motor.mass, p.sight_h, p.g);
        let (m_all, m_vr) = (p.stand_m + p.sight_m + m_r, p.sight_m + m_r);
        let [s1, s2, s3] = self.element_forces(x, inp);
        let free = (1.0 - p.recoil) * motor.thrust;
        let (m12, m13, m14) = (-m_vr * h * sp, m_r * x_r * cpsi, m_r * spsi);
        let (m23, m24) = (m_r * h * x_r * sd, -m_r * h * cd);
        #[rustfmt::skip]
        let mass = Matrix4::new(
            m_all, m12, m13, m14,
            m12, p.stand_j + m_vr * h * h, m23, m24,
            m13, m23, p.sight_j + motor.inertia + m_r * x_r * x_r, 0.0,
            m14, m24, 0.0, m_r,
        );
        let (ww, wv2, vw) = (w * w, w_v * w_v, v_r * w_v);
        let force = Vector4::new(
            -s1 - s2 - m_all * g + m_vr * h * cp * ww + m_r * x_r * spsi * wv2
                - 2.0 * m_r * cpsi * vw
                + free * spsi,
            -p.legs_l1 * s1 + p.legs_l2 * s2 + s3 + m_vr * g * h * sp
                - m_r * h * x_r * cd * wv2
                - 2.0 * m_r * h * sd * vw
                - free * h * cd,
            -s3 - m_r * g * x_r * cpsi + m_r * h * x_r * cd * ww - 2.0 * m_r * x_r * vw,
            motor.thrust - m_r * g * spsi + m_r * h * sd * ww + m_r * x_r * wv2,
        );
        (Equations { mass, force }, [s1, s2, s3])
    }

    /// q̈ after the exit [eq:exited], in closed form: the assembly of `equations_of` for the
    /// stand, the massless tube and its sight, x_r frozen, written out. With s, c the sine and
    /// cosine of φ_p, ω = φ̇_p and S₁, S₂, S₃ the element forces:
    /// M = [[m_p + m_v, −m_v h s, 0], [−m_v h s, J_p + m_v h², 0], [0, 0, J_v]],
    /// f = [−(m_p + m_v) g + m_v h ω² c − S₁ − S₂, m_v g h s − l₁ S₁ + l₂ S₂ + S₃, −S₃].
    /// (tests/physics.rs holds it to the general assembly.)
    #[inline]
    pub fn exited_accelerations(&self, x: &State, inp: &Inputs) -> Option<Vector4<f64>> {
        let trig = super::kinematics::sin_cos(x[PHI_P]);
        self.exited_dynamics(x, inp, trig).map(|(qdd, _)| qdd)
    }

    /// The accelerations after the exit and the element forces they come from (for the
    /// outputs, which carry both); `(s, c)` the sine and cosine of φ_p. A call of its own
    /// (the right-hand side's: inlined there it costs the steps more).
    #[inline(never)]
    pub fn exited_dynamics(
        &self,
        x: &State,
        inp: &Inputs,
        trig: (f64, f64),
    ) -> Option<(Vector4<f64>, [f64; 3])> {
        self.exited_dynamics_inlined(x, inp, trig)
    }

    /// [`Model::exited_dynamics`] inlined where it is called (the outputs at a point).
    #[inline(always)]
    pub fn exited_dynamics_inlined(
        &self,
        x: &State,
        inp: &Inputs,
        (s, c): (f64, f64),
    ) -> Option<(Vector4<f64>, [f64; 3])> {
        let (p, l) = (&self.params, &self.lumped);
        let w = x[4 + PHI_P];
        let [s1, s2, s3] = self.element_forces(x, inp);
        // −(m_p + m_v)·g + m_v·h·w²·c − S₁ − S₂ and m_v·g·h·s − l₁·S₁ + l₂·S₂ + S₃.
        let f_y = -l.weight + l.sight_moment * w * w * c - s1 - s2;
        let f_phi = l.sight_moment_g * s - p.legs_l1 * s1 + p.legs_l2 * s2 + s3;
        // The mass matrix [[a, b], [b, d]]: a = m_p + m_v, b = −m_v·h·s, d = J_p + m_v·h².
        let (a, b, d) = (l.mass, -l.sight_moment * s, l.pitch_inertia);
        let det = l.product - b * b;
        if !(det > 0.0 && p.sight_j > 0.0) {
            return None;
        }
        let qdd = Vector4::new(
            (d * f_y - b * f_phi) / det,
            (a * f_phi - b * f_y) / det,
            -s3 / p.sight_j,
            0.0,
        );
        Some((qdd, [s1, s2, s3]))
    }

    /// The element forces, positive in tension: S₁ and S₂ of the front and rear legs, S₃ of
    /// the hinge (the elements of `configuration`, written out; the same in every phase, for
    /// both closed forms).
    #[inline(always)]
    pub fn element_forces(&self, x: &State, inp: &Inputs) -> [f64; 3] {
        let p = &self.params;
        let (y, phi, phi_v) = (x[Y_P], x[PHI_P], x[PHI_V]);
        let (v, w, w_v) = (x[4 + Y_P], x[4 + PHI_P], x[4 + PHI_V]);
        [
            p.legs_k1 * (self.preload.lambda11 + y + p.legs_l1 * phi - inp.y1)
                + p.legs_c1 * (v + p.legs_l1 * w - inp.v1),
            p.legs_k2 * (self.preload.lambda12 + y - p.legs_l2 * phi - inp.y2)
                + p.legs_c2 * (v - p.legs_l2 * w - inp.v2),
            p.sight_k * (self.preload.lambda31 + phi_v - phi) + p.sight_c * (w_v - w),
        ]
    }

    /// dx/dt for the state x = [q, q̇]. NaN where M is singular, so a solver sees it.
    pub fn derivative(
        &self,
        t: impl Into<Instant>,
        x: &State,
        phase: Phase,
        inp: &Inputs,
    ) -> State {
        let qdd = match self.accelerations(t, x, phase, inp) {
            Some(a) => a.qdd,
            None => Vector4::repeat(f64::NAN),
        };
        let mut dx = State::zeros();
        dx.fixed_rows_mut::<4>(0).copy_from(&x.fixed_rows::<4>(4));
        dx.fixed_rows_mut::<4>(4).copy_from(&qdd);
        if let Some(i) = phase.frozen() {
            dx[i] = 0.0;
            dx[4 + i] = 0.0;
        }
        dx
    }

    /// Total mechanical energy T + V: springs from their unloaded state, gravity from the
    /// static heights of the centres of mass [eq:energy].
    pub fn energy(&self, t: impl Into<Instant>, x: &State, phase: Phase, inp: &Inputs) -> f64 {
        let c = self.configuration(t, x, phase, inp);
        let (q, qd) = split(x);
        let eq = self.equations_of(&c, x);
        let kinetic = 0.5 * qd.dot(&(eq.mass * qd));
        let gravity: f64 = c
            .bodies
            .iter()
            .map(|b| b.mass * self.params.g * b.com.r.y)
            .sum();
        let elastic: f64 = c
            .elements
            .iter()
            .map(|e| 0.5 * e.k * e.deflection(&q).powi(2))
            .sum();
        kinetic + gravity + elastic
    }

    /// The highest natural angular frequency of the loaded launcher at rest [rad/s]
    /// [eq:fastest-mode]: the
    /// square root of the largest eigenvalue of M⁻¹K, K = Σ k ∇λᵀ∇λ, on the coordinates that
    /// are free while the missile is held.
    pub fn fastest_mode(&self) -> f64 {
        self.natural_frequencies()[3]
    }

    /// The natural angular frequencies of the loaded launcher at rest [rad/s], ascending: the
    /// square roots of the eigenvalues of M⁻¹K as in [eq:fastest-mode]; the first is the zero
    /// of the frozen x_r. NaN if M is not positive definite.
    pub fn natural_frequencies(&self) -> [f64; 4] {
        let x = self.initial_state();
        let c = self.configuration(self.params.t_fire, &x, Phase::Held, &Inputs::default());
        let mut eq = self.equations_of(&c, &x);
        let mut k = Matrix4::zeros();
        for e in &c.elements {
            k += e.k * e.grad.transpose() * e.grad;
        }
        // Freeze x_r as in the held phase: unit mass, zero stiffness.
        eq.mass.row_mut(X_R).fill(0.0);
        eq.mass.column_mut(X_R).fill(0.0);
        eq.mass[(X_R, X_R)] = 1.0;
        let Some(chol) = eq.mass.cholesky() else {
            return [f64::NAN; 4];
        };
        let l_inv = chol.l().try_inverse().unwrap_or_else(Matrix4::zeros);
        let a = l_inv * k * l_inv.transpose();
        let a = 0.5 * (a + a.transpose());
        let mut w: [f64; 4] = a.symmetric_eigenvalues().map(|l| l.max(0.0).sqrt()).into();
        w.sort_by(f64::total_cmp);
        w
    }
}
