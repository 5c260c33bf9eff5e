//! Road profiles seen by a wheel at constant speed, as sums of cosines in
//! time, each switched on over a window: exact to integrate and the same at
//! any communication step.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// `amplitude cos(omega t + phase)` for `start <= t < end`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cosine {
    pub amplitude: f64,
    /// rad/s (0 for a constant).
    pub omega: f64,
    pub phase: f64,
    pub start: f64,
    pub end: f64,
}

impl Cosine {
    fn always(amplitude: f64, omega: f64, phase: f64) -> Self {
        Self {
            amplitude,
            omega,
            phase,
            start: f64::NEG_INFINITY,
            end: f64::INFINITY,
        }
    }

    pub fn active(&self, t: f64) -> bool {
        self.start <= t && t < self.end
    }
}

/// ISO 8608 road classes A to H: `Gd(n0)` at `n0 = 0.1` cycles/m is the
/// geometric mean of the class, `16e-6 * 4^class` m^3.
pub fn iso8608_gd_n0(class: u32) -> f64 {
    16e-6 * 4f64.powi(class as i32)
}

/// Reference spatial frequency of ISO 8608, cycles/m.
pub const ISO8608_N0: f64 = 0.1;

/// SplitMix64: a small, well-mixed generator, so that a seed gives the same
/// road on every platform.
pub(crate) struct SplitMix64(pub(crate) u64);

impl SplitMix64 {
    pub(crate) fn next_unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A road as a sum of windowed cosines of time.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Road {
    pub cosines: Vec<Cosine>,
}

impl Road {
    pub fn flat() -> Self {
        Self::default()
    }

    /// A `1 - cos` bump of `height` and `length` (m) starting `position` m
    /// down the road, crossed at `speed` m/s.
    pub fn bump(height: f64, length: f64, position: f64, speed: f64) -> Self {
        let (start, end) = (position / speed, (position + length) / speed);
        let omega = 2.0 * PI * speed / length;
        let half = 0.5 * height;
        let window = |c: Cosine| Cosine { start, end, ..c };
        Self {
            cosines: vec![
                window(Cosine::always(half, 0.0, 0.0)),
                // -h/2 cos(omega (t - start)) = h/2 cos(omega t + pi - omega start)
                window(Cosine::always(half, omega, PI - omega * start)),
            ],
        }
    }

    /// `amplitude sin(2 pi x / wavelength)` at `x = speed t`.
    pub fn sine(amplitude: f64, wavelength: f64, speed: f64) -> Self {
        Self {
            cosines: vec![Cosine::always(amplitude, 2.0 * PI * speed / wavelength, -0.5 * PI)],
        }
    }

    /// An ISO 8608 random road of `class` (0 = A ... 7 = H) with waviness 2,
    /// `Gd(n) = Gd(n0) (n / n0)^-2`, by harmonic superposition of `count`
    /// cosines over `n_min..n_max` cycles/m: one per band of equal width at
    /// a uniformly drawn spatial frequency inside it and a uniform phase, with
    /// amplitude `sqrt(2 Gd(n) dn)` so that the variance is the PSD's integral.
    pub fn iso8608(class: u32, speed: f64, seed: u64, n_min: f64, n_max: f64, count: usize) -> Self {
        let mut random = SplitMix64(seed);
        let width = (n_max - n_min) / count as f64;
        let gd0 = iso8608_gd_n0(class);
        let cosines = (0..count)
            .map(|i| {
                let n = n_min + (i as f64 + random.next_unit()) * width;
                let gd = gd0 * (ISO8608_N0 / n).powi(2);
                Cosine::always(
                    (2.0 * gd * width).sqrt(),
                    2.0 * PI * n * speed,
                    2.0 * PI * random.next_unit(),
                )
            })
            .collect();
        Self { cosines }
    }

    /// Height and its rate at time `t`.
    pub fn at(&self, t: f64) -> (f64, f64) {
        self.cosines
            .iter()
            .filter(|c| c.active(t))
            .fold((0.0, 0.0), |(r, rd), c| {
                let (s, co) = (c.omega * t + c.phase).sin_cos();
                (r + c.amplitude * co, rd - c.amplitude * c.omega * s)
            })
    }

    /// Second time derivative of the height at `t`.
    pub fn acceleration(&self, t: f64) -> f64 {
        self.cosines
            .iter()
            .filter(|c| c.active(t))
            .map(|c| -c.amplitude * c.omega * c.omega * (c.omega * t + c.phase).cos())
            .sum()
    }

    /// The window edges strictly inside `(t0, t1)`, sorted, without repeats.
    pub fn edges(&self, t0: f64, t1: f64) -> Vec<f64> {
        let mut edges = Vec::new();
        let mut t = t0;
        while let Some(edge) = self.next_edge(t, t1) {
            edges.push(edge);
            t = edge;
        }
        edges
    }

    /// The smallest window edge strictly inside `(after, before)`, by a scan
    /// of the cosines: no allocation.
    pub fn next_edge(&self, after: f64, before: f64) -> Option<f64> {
        self.cosines
            .iter()
            .flat_map(|c| [c.start, c.end])
            .filter(|&t| t > after && t < before)
            .min_by(f64::total_cmp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bump_profile() {
        let road = Road::bump(0.1, 2.0, 4.0, 10.0);
        assert_eq!(road.at(0.39), (0.0, 0.0));
        let (peak, rate) = road.at(0.5);
        assert!((peak - 0.1).abs() < 1e-15 && rate.abs() < 1e-12);
        assert!(road.at(0.4).0.abs() < 1e-15 && road.at(0.6).0 == 0.0);
        assert_eq!(road.edges(0.0, 1.0), vec![0.4, 0.6]);
    }

    #[test]
    fn next_edge_walks_the_edges_in_order() {
        // Two overlapping bumps and an unwindowed cosine: the edges in order,
        // each once, strictly inside the interval.
        let mut road = Road::bump(0.1, 2.0, 4.0, 10.0);
        road.cosines.extend(Road::bump(0.1, 4.0, 5.0, 10.0).cosines);
        road.cosines.extend(Road::sine(0.01, 3.0, 10.0).cosines);
        let mut t = f64::NEG_INFINITY;
        let mut seen = Vec::new();
        while let Some(edge) = road.next_edge(t, f64::INFINITY) {
            seen.push(edge);
            t = edge;
        }
        assert_eq!(seen, vec![0.4, 0.5, 0.6, 0.9]);
        assert_eq!(road.next_edge(0.4, 0.6), Some(0.5));
        assert_eq!(road.next_edge(0.4, 0.5), None);
        assert_eq!(road.edges(0.4, 0.9), vec![0.5, 0.6]);
        assert_eq!(road.next_edge(f64::NAN, 1.0), None);
    }

    #[test]
    fn iso_road_variance_is_the_psd_integral() {
        // Var = integral Gd(n0) n0^2 / n^2 dn = Gd(n0) n0^2 (1/n_min - 1/n_max);
        // with 4000 cosines drawn in equal bands the sum of a^2/2 is within
        // a fraction of a percent of it (the band sampling of 1/n^2).
        let (n_min, n_max) = (0.05, 2.0);
        let road = Road::iso8608(2, 20.0, 7, n_min, n_max, 4000);
        let variance: f64 = road.cosines.iter().map(|c| 0.5 * c.amplitude * c.amplitude).sum();
        let expected = iso8608_gd_n0(2) * ISO8608_N0 * ISO8608_N0 * (1.0 / n_min - 1.0 / n_max);
        assert!((variance / expected - 1.0).abs() < 5e-3, "{variance} vs {expected}");
        assert_eq!(
            road,
            Road::iso8608(2, 20.0, 7, n_min, n_max, 4000),
            "reproducible from the seed"
        );
        assert_ne!(road, Road::iso8608(2, 20.0, 8, n_min, n_max, 4000));
    }
}
