//! The vehicle side: the unsprung mass and tyre of a quarter car, and the
//! monolithic quarter car with the BS-EHSA as its suspension (the exact
//! reference for co-simulation).

use super::Params;
use super::harmonic::Matrices;
use super::road::ISO8608_N0;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Unsprung mass and tyre.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wheel {
    /// Unsprung mass (wheel, hub, brake, half the links), kg.
    pub m_u: f64,
    /// Tyre vertical stiffness, N/m.
    pub k_t: f64,
    /// Tyre damping, N s/m (usually neglected).
    pub c_t: f64,
}

impl Wheel {
    /// A mid-size passenger car's corner: 40 kg unsprung and a 200 kN/m tyre
    /// put the wheel-hop mode near 11 Hz, the usual 10-12 Hz of passenger cars
    /// (Gillespie, Fundamentals of Vehicle Dynamics, 1992, ch. 5).
    pub const TYPICAL: Self = Self {
        m_u: 40.0,
        k_t: 200_000.0,
        c_t: 0.0,
    };

    /// The wheel alone, coordinate `y` (hub), driven by the road through the
    /// tyre and by the strut force `F` (positive up) on the hub.
    pub fn matrices(&self) -> Matrices {
        Matrices {
            mass: vec![vec![self.m_u]],
            damping: vec![vec![self.c_t]],
            stiffness: vec![vec![self.k_t]],
            road: vec![self.k_t],
            road_rate: vec![self.c_t],
            force: vec![1.0],
        }
    }
}

/// The monolithic quarter car in coordinates `(z, y)` (stroke, hub): body
/// `m (y'' + z'') = -F_base`, harvester `m_eq z'' + c_eq z' + k z = -m y''`,
/// hub `m_u y'' = F_base - k_t (y - r) - c_t (y' - r')`, so that
/// `[m_eq m; m m + m_u] [z''; y''] = [-c_eq z' - k z; -k_t (y - r) - c_t (y' - r')]`.
pub fn quarter_car(p: &Params, r_load: f64, w: &Wheel) -> Matrices {
    Matrices {
        mass: vec![vec![p.equivalent_mass(), p.m], vec![p.m, p.m + w.m_u]],
        damping: vec![vec![p.damping(r_load), 0.0], vec![0.0, w.c_t]],
        stiffness: vec![vec![p.k, 0.0], vec![0.0, w.k_t]],
        road: vec![0.0, w.k_t],
        road_rate: vec![0.0, w.c_t],
        force: vec![0.0, 0.0],
    }
}

/// Mean power dissipated by the suspension damper of a quarter car on a
/// road of waviness 2 at `speed`: `pi^2 k_t Gd(n0) n0^2 V`, whatever the
/// masses, suspension stiffness, damping and inertance, with no tyre damping
/// (Zuo and Zhang, J. Vib. Acoust. 135, 2013).
pub fn zuo_zhang_power(k_t: f64, gd_n0: f64, speed: f64) -> f64 {
    PI * PI * k_t * gd_n0 * ISO8608_N0 * ISO8608_N0 * speed
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harmonic::HarmonicSystem;
    use crate::road::Road;

    #[test]
    fn damper_power_on_a_white_velocity_road_is_zuo_zhangs() {
        // P = c_eq int_0^inf |z'(f)|^2 G_r(f) df with G_r(f) = Gd n0^2 V / f^2
        // (ISO 8608 w = 2 in time), by the trapezoid rule in log f over
        // 1e-4..1e4 Hz with 4000 points a decade (the lightest damping here has a 1.5 % half-power
        // band, ~25 points wide): the integrand is smooth in
        // log f and negligible at both ends, so 1e-6 relative is reached.
        let (gd, speed) = (64e-6, 26.7);
        for (m, k, r_load, j_b) in [
            (300.0, 10795.0, 10.0, 1.248e-4),
            (400.0, 30000.0, 100.0, 1e-3),
            (250.0, 20000.0, 490.0, 0.0),
        ] {
            let p = Params {
                m,
                k,
                j_b,
                ..Params::PAPER
            };
            let system = HarmonicSystem::new(&quarter_car(&p, r_load, &Wheel::TYPICAL), Road::flat());
            let c = p.damping(r_load);
            let points = 8 * 4000;
            let mut integral = 0.0;
            let mut previous: Option<(f64, f64)> = None;
            for i in 0..=points {
                let f = 10f64.powf(-4.0 + 8.0 * i as f64 / points as f64);
                let w = 2.0 * PI * f;
                let z = system.unit_road_response(w)[0];
                let density = c * (w * z.norm()).powi(2) * gd * ISO8608_N0 * ISO8608_N0 * speed / (f * f);
                // integral over log f: density * f d(ln f)
                let y = density * f;
                if let Some((x0, y0)) = previous {
                    integral += 0.5 * (y + y0) * (f.ln() - x0);
                }
                previous = Some((f.ln(), y));
            }
            let expected = zuo_zhang_power(Wheel::TYPICAL.k_t, gd, speed);
            assert!(
                (integral / expected - 1.0).abs() < 1e-6,
                "m={m}: {integral} vs {expected}"
            );
        }
    }
}
