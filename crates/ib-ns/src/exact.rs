//! Exact solutions and exact discrete rates for verifying fluid solvers.
//!
//! All solutions live on the periodic box `[0, 2 pi]^D` (origin at 0). Pressures follow this
//! crate's sign convention (`+ grad p` on the left of the momentum equation) and are given with
//! zero mean over the box.

/// The 2D Taylor–Green vortex, an exact solution of the Navier–Stokes equations:
///
/// ```text
///   u = -cos x sin y e^{-2 nu t},   v = sin x cos y e^{-2 nu t}
///   p = -rho/4 (cos 2x + cos 2y) e^{-4 nu t}            (Navier–Stokes)
///   p = 0                                                (Stokes: no nonlinear term to balance)
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaylorGreen2d {
    /// Kinematic viscosity `nu = mu / rho`.
    pub nu: f64,
    /// Density (scales the pressure).
    pub rho: f64,
}

impl TaylorGreen2d {
    /// Velocity at `x` and time `t`.
    pub fn velocity(&self, x: [f64; 2], t: f64) -> [f64; 2] {
        let e = (-2.0 * self.nu * t).exp();
        [-x[0].cos() * x[1].sin() * e, x[0].sin() * x[1].cos() * e]
    }

    /// Navier–Stokes pressure at `x` and time `t` (zero mean).
    pub fn pressure(&self, x: [f64; 2], t: f64) -> f64 {
        -0.25 * self.rho * ((2.0 * x[0]).cos() + (2.0 * x[1]).cos()) * (-4.0 * self.nu * t).exp()
    }

    /// Kinetic energy `rho/2 int |u|^2` over the box: `rho pi^2 e^{-4 nu t}`.
    pub fn kinetic_energy(&self, t: f64) -> f64 {
        self.rho * std::f64::consts::PI.powi(2) * (-4.0 * self.nu * t).exp()
    }
}

/// The 2D Taylor–Green vortex carried by a uniform flow `U` (a Galilean transform of
/// [`TaylorGreen2d`], also an exact Navier–Stokes solution; IBAMR's test uses `U = (1, 1)`):
///
/// ```text
///   u(x, t) = U + u_TG(x - U t, t),     p(x, t) = p_TG(x - U t, t)
/// ```
///
/// Unlike the standing vortex, whose nonlinear term is a pure gradient that the projection
/// removes, here `U . grad u_TG` is not a gradient, so the time discretization of advection
/// shows in the velocity error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TranslatingTaylorGreen2d {
    /// Kinematic viscosity `nu = mu / rho`.
    pub nu: f64,
    /// Density (scales the pressure).
    pub rho: f64,
    /// The uniform carrier velocity `U`.
    pub carrier: [f64; 2],
}

impl TranslatingTaylorGreen2d {
    fn standing(&self) -> TaylorGreen2d {
        TaylorGreen2d {
            nu: self.nu,
            rho: self.rho,
        }
    }

    fn moving(&self, x: [f64; 2], t: f64) -> [f64; 2] {
        [x[0] - self.carrier[0] * t, x[1] - self.carrier[1] * t]
    }

    /// Velocity at `x` and time `t`.
    pub fn velocity(&self, x: [f64; 2], t: f64) -> [f64; 2] {
        let v = self.standing().velocity(self.moving(x, t), t);
        [self.carrier[0] + v[0], self.carrier[1] + v[1]]
    }

    /// Pressure at `x` and time `t` (zero mean).
    pub fn pressure(&self, x: [f64; 2], t: f64) -> f64 {
        self.standing().pressure(self.moving(x, t), t)
    }
}

/// The 3D Taylor–Green field `u = (sin x cos y cos z, -cos x sin y cos z, 0) e^{-3 nu t}`.
///
/// It is an exact solution of the unsteady **Stokes** equations (with zero pressure) only: its
/// nonlinear term is not a gradient, and with advection it is the classic transition benchmark
/// without a closed form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaylorGreen3dStokes {
    /// Kinematic viscosity `nu = mu / rho`.
    pub nu: f64,
}

impl TaylorGreen3dStokes {
    /// Velocity at `x` and time `t`.
    pub fn velocity(&self, x: [f64; 3], t: f64) -> [f64; 3] {
        let e = (-3.0 * self.nu * t).exp();
        let (sx, cx) = x[0].sin_cos();
        let (sy, cy) = x[1].sin_cos();
        let cz = x[2].cos();
        [sx * cy * cz * e, -cx * sy * cz * e, 0.0]
    }
}

/// The Arnold–Beltrami–Childress flow, an exact 3D solution of the Navier–Stokes equations:
///
/// ```text
///   u = (a sin z + c cos y, b sin x + a cos z, c sin y + b cos x) e^{-nu t}
///   p = -rho |u|^2 / 2 + rho (a^2 + b^2 + c^2) e^{-2 nu t} / 2      (zero mean)
/// ```
///
/// `curl u = u` (a Beltrami field), so `(u . grad) u = grad |u|^2/2` is balanced by the pressure
/// and the flow decays like a Stokes eigenmode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AbcFlow {
    /// Coefficient of `sin z`, `cos z`.
    pub a: f64,
    /// Coefficient of `sin x`, `cos x`.
    pub b: f64,
    /// Coefficient of `sin y`, `cos y`.
    pub c: f64,
    /// Kinematic viscosity `nu = mu / rho`.
    pub nu: f64,
    /// Density (scales the pressure).
    pub rho: f64,
}

impl AbcFlow {
    /// Velocity at `x` and time `t`.
    pub fn velocity(&self, x: [f64; 3], t: f64) -> [f64; 3] {
        let e = (-self.nu * t).exp();
        let (sx, cx) = x[0].sin_cos();
        let (sy, cy) = x[1].sin_cos();
        let (sz, cz) = x[2].sin_cos();
        [
            (self.a * sz + self.c * cy) * e,
            (self.b * sx + self.a * cz) * e,
            (self.c * sy + self.b * cx) * e,
        ]
    }

    /// Pressure at `x` and time `t` (zero mean).
    pub fn pressure(&self, x: [f64; 3], t: f64) -> f64 {
        let u = self.velocity(x, t);
        let mean =
            (self.a * self.a + self.b * self.b + self.c * self.c) * (-2.0 * self.nu * t).exp();
        -0.5 * self.rho * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - mean)
    }
}

/// Eigenvalue magnitude `Lambda = sum_d 4 sin^2(k_d h / 2) / h^2` of the MAC Laplacian on a
/// Fourier mode of wavenumbers `k` (so `L e^{i k.x} = -Lambda e^{i k.x}` on the grid).
pub fn mac_laplacian_eigenvalue<const D: usize>(k: [f64; D], h: f64) -> f64 {
    k.iter()
        .map(|&kd| {
            let s = (0.5 * kd * h).sin();
            4.0 * s * s / (h * h)
        })
        .sum()
}

/// Per-step amplification `(1 - nu dt Lambda / 2) / (1 + nu dt Lambda / 2)` of a Stokes
/// eigenmode of discrete eigenvalue magnitude `lambda` under Crank–Nicolson.
pub fn crank_nicolson_amplification(nu: f64, dt: f64, lambda: f64) -> f64 {
    let x = 0.5 * nu * dt * lambda;
    (1.0 - x) / (1.0 + x)
}
