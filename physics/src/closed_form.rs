//! Closed-form solution of Eq. 6 under the internal sine, independent of the
//! matrix exponential: the reference the stepper and the FMU are checked on.

use super::Params;

/// The homogeneous part of the response.
#[derive(Clone, Copy, Debug)]
enum Homogeneous {
    /// `e^(s t) (c1 cos(wd t) + c2 sin(wd t))`.
    Under { s: f64, wd: f64, c1: f64, c2: f64 },
    /// `c1 e^(l1 t) + c2 e^(l2 t)`.
    Over { l1: f64, l2: f64, c1: f64, c2: f64 },
    /// `(c1 + c2 t) e^(l t)`.
    Critical { l: f64, c1: f64, c2: f64 },
}

/// `z(t)` for `m_eq z'' + c z' + k z = m A w^2 sin(w t)` from `z(t0) = z0`,
/// `z'(t0) = v0`.
#[derive(Clone, Copy, Debug)]
pub struct SineResponse {
    t0: f64,
    w: f64,
    /// Steady part `zs sin(w t) + zc cos(w t)`.
    zs: f64,
    zc: f64,
    homogeneous: Homogeneous,
    load_power_gain: f64,
}

impl SineResponse {
    /// From the initial conditions in `p` at `t = 0`.
    pub fn new(p: &Params, r_load: f64) -> Self {
        Self::from_state(p, r_load, 0.0, p.z0, p.v0)
    }

    /// From stroke `z0` and velocity `v0` at time `t0`.
    pub fn from_state(p: &Params, r_load: f64, t0: f64, z0: f64, v0: f64) -> Self {
        let (m_eq, c, k) = (p.equivalent_mass(), p.damping(r_load), p.k);
        let w = p.excitation_pulsation();
        let force = p.m * p.amplitude * w * w;
        let (kk, cc) = (k - m_eq * w * w, c * w);
        let den = kk * kk + cc * cc;
        let (zs, zc) = (force * kk / den, -force * cc / den);
        // Initial conditions left for the homogeneous part.
        let (s0, c0) = (w * t0).sin_cos();
        let z0 = z0 - (zs * s0 + zc * c0);
        let v0 = v0 - w * (zs * c0 - zc * s0);
        let disc = c * c - 4.0 * m_eq * k;
        let homogeneous = if disc < 0.0 {
            let s = -c / (2.0 * m_eq);
            let wd = (-disc).sqrt() / (2.0 * m_eq);
            Homogeneous::Under {
                s,
                wd,
                c1: z0,
                c2: (v0 - s * z0) / wd,
            }
        } else if disc > 0.0 {
            let root = disc.sqrt();
            let (l1, l2) = ((-c + root) / (2.0 * m_eq), (-c - root) / (2.0 * m_eq));
            let c1 = (v0 - l2 * z0) / (l1 - l2);
            Homogeneous::Over {
                l1,
                l2,
                c1,
                c2: z0 - c1,
            }
        } else {
            let l = -c / (2.0 * m_eq);
            Homogeneous::Critical {
                l,
                c1: z0,
                c2: v0 - l * z0,
            }
        };
        Self {
            t0,
            w,
            zs,
            zc,
            homogeneous,
            load_power_gain: p.load_power_gain(r_load),
        }
    }

    /// Stroke and stroke velocity at time `t`.
    pub fn state(&self, t: f64) -> (f64, f64) {
        let (s, c) = (self.w * t).sin_cos();
        let zp = self.zs * s + self.zc * c;
        let vp = self.w * (self.zs * c - self.zc * s);
        let t = t - self.t0;
        let (zh, vh) = match self.homogeneous {
            Homogeneous::Under { s: sg, wd, c1, c2 } => {
                let (sn, cs) = (wd * t).sin_cos();
                let e = (sg * t).exp();
                let z = e * (c1 * cs + c2 * sn);
                (z, sg * z + e * wd * (c2 * cs - c1 * sn))
            }
            Homogeneous::Over { l1, l2, c1, c2 } => {
                let (e1, e2) = ((l1 * t).exp(), (l2 * t).exp());
                (c1 * e1 + c2 * e2, c1 * l1 * e1 + c2 * l2 * e2)
            }
            Homogeneous::Critical { l, c1, c2 } => {
                let e = (l * t).exp();
                ((c1 + c2 * t) * e, (c2 + l * (c1 + c2 * t)) * e)
            }
        };
        (zp + zh, vp + vh)
    }

    /// Steady-state stroke amplitude `Z`, m.
    pub fn steady_amplitude(&self) -> f64 {
        self.zs.hypot(self.zc)
    }

    /// Steady-state mean load power `0.5 g (w Z)^2`, W.
    pub fn steady_mean_load_power(&self) -> f64 {
        let vz = self.w * self.steady_amplitude();
        0.5 * self.load_power_gain * vz * vz
    }
}

/// Load resistance that maximises the steady mean load power, Ohm.
///
/// With `R = R_int + R_load`, `c = G / R` and `X = |k - m_eq w^2|`, the power is
/// `P ∝ c R_load / R / (X^2 + c^2 w^2) = G R_load / (X^2 R^2 + G^2 w^2)`;
/// setting `dP/dR_load = 0` gives `R_load^2 = R_int^2 + (G w / X)^2`.
pub fn optimal_load(p: &Params) -> f64 {
    let g = p.damping(0.0) * p.r_int;
    let w = p.excitation_pulsation();
    let x = (p.k - p.equivalent_mass() * w * w).abs();
    (p.r_int * p.r_int + (g * w / x).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn satisfies_the_ode_and_the_initial_conditions() {
        // Residual of Eq. 6 by central differences, for under- and overdamped
        // cases, with non-zero initial conditions.
        for (m, k, r) in [(24.0, 73320.0, 490.0), (16.0, 10795.0, 10.0)] {
            let p = Params {
                m,
                k,
                z0: 2e-3,
                v0: -0.1,
                ..Params::PAPER
            };
            let sol = SineResponse::new(&p, r);
            let (z0, v0) = sol.state(0.0);
            assert!((z0 - 2e-3).abs() < 1e-15 && (v0 + 0.1).abs() < 1e-14);
            let (m_eq, c, w) = (p.equivalent_mass(), p.damping(r), p.excitation_pulsation());
            let f0 = p.m * p.amplitude * w * w;
            for t in [0.1, 0.77, 3.0] {
                let dt = 1e-5;
                let (_, vm) = sol.state(t - dt);
                let (z, v) = sol.state(t);
                let (_, vp) = sol.state(t + dt);
                let a = (vp - vm) / (2.0 * dt);
                let residual = m_eq * a + c * v + k * z - f0 * (w * t).sin();
                // Central differences are good to ~ (w dt)^2 ~ 1e-7 of f0.
                assert!(residual.abs() < 1e-6 * f0, "{residual}");
            }
        }
    }

    #[test]
    fn optimal_load_is_a_maximum() {
        for m in [16.0, 100.0, 600.0] {
            let p = Params {
                m,
                frequency: 4.0,
                ..Params::PAPER
            };
            let r = optimal_load(&p);
            let power = |r: f64| SineResponse::new(&p, r).steady_mean_load_power();
            assert!(power(r) > power(r * 1.01) && power(r) > power(r * 0.99));
        }
    }
}
