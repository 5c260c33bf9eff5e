//! A scalar abstraction so that the algebraic output map can be evaluated both
//! on plain `f64` and on forward-mode dual numbers (exact partial derivatives
//! for `fmi2GetDirectionalDerivative`, no finite differences).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The operations the output map needs.
pub trait Scalar:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// A value that does not depend on any seeded variable.
    fn constant(x: f64) -> Self;
    /// The plain value.
    fn value(self) -> f64;
    fn sqrt(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
}

impl Scalar for f64 {
    fn constant(x: f64) -> Self {
        x
    }
    fn value(self) -> f64 {
        self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
}

/// A dual number `re + du ε` with `ε² = 0`: `du` carries the derivative along
/// one seed direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual {
    pub re: f64,
    pub du: f64,
}

impl Dual {
    pub fn new(re: f64, du: f64) -> Self {
        Self { re, du }
    }
}

impl Add for Dual {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.du + o.du)
    }
}

impl Sub for Dual {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.du - o.du)
    }
}

impl Mul for Dual {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re, self.du * o.re + self.re * o.du)
    }
}

impl Div for Dual {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        Self::new(self.re / o.re, (self.du * o.re - self.re * o.du) / (o.re * o.re))
    }
}

impl Neg for Dual {
    type Output = Self;
    fn neg(self) -> Self {
        Self::new(-self.re, -self.du)
    }
}

impl Scalar for Dual {
    fn constant(x: f64) -> Self {
        Self::new(x, 0.0)
    }
    fn value(self) -> f64 {
        self.re
    }
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        Self::new(r, self.du / (2.0 * r))
    }
    fn sin(self) -> Self {
        Self::new(self.re.sin(), self.du * self.re.cos())
    }
    fn cos(self) -> Self {
        Self::new(self.re.cos(), -self.du * self.re.sin())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dual_derivatives_match_calculus() {
        // f(x) = sin(x) * sqrt(x) / (1 + x), f'(x) by hand.
        let x = 0.7_f64;
        let f = |x: Dual| x.sin() * x.sqrt() / (Dual::constant(1.0) + x);
        let d = f(Dual::new(x, 1.0));
        let expected = (x.cos() * x.sqrt() + x.sin() / (2.0 * x.sqrt())) / (1.0 + x)
            - x.sin() * x.sqrt() / ((1.0 + x) * (1.0 + x));
        // Both sides are a handful of roundings apart.
        assert!((d.du - expected).abs() < 1e-15);
        assert_eq!(d.re, x.sin() * x.sqrt() / (1.0 + x));
    }
}
