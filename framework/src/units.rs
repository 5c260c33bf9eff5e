//! Units as the variable table writes them ("N.s/m", "kg.m2", "1/m"),
//! parsed into the SI base-unit exponents of `UnitDefinitions`. The table's
//! unit strings are the only source: a unit this parser does not know is an
//! error where the description is generated (and in the conformance suite),
//! never a silently missing definition.

/// Exponents of kg, m, s, A, K, mol, cd, rad (the `BaseUnit` attributes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    pub name: &'static str,
    pub exponents: [i32; 8],
}

/// The names of [`Unit::exponents`], as FMI 2.0 spells the attributes.
pub const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// Coherent SI symbols and their exponents. No prefixes other than kg's:
/// the FMUs work in SI.
const SYMBOLS: &[(&str, [i32; 8])] = &[
    ("1", [0; 8]),
    ("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
    ("m", [0, 1, 0, 0, 0, 0, 0, 0]),
    ("s", [0, 0, 1, 0, 0, 0, 0, 0]),
    ("A", [0, 0, 0, 1, 0, 0, 0, 0]),
    ("K", [0, 0, 0, 0, 1, 0, 0, 0]),
    ("mol", [0, 0, 0, 0, 0, 1, 0, 0]),
    ("cd", [0, 0, 0, 0, 0, 0, 1, 0]),
    ("rad", [0, 0, 0, 0, 0, 0, 0, 1]),
    ("Hz", [0, 0, -1, 0, 0, 0, 0, 0]),
    ("N", [1, 1, -2, 0, 0, 0, 0, 0]),
    ("J", [1, 2, -2, 0, 0, 0, 0, 0]),
    ("W", [1, 2, -3, 0, 0, 0, 0, 0]),
    ("V", [1, 2, -3, -1, 0, 0, 0, 0]),
    ("Ohm", [1, 2, -3, -2, 0, 0, 0, 0]),
    ("C", [0, 0, 1, 1, 0, 0, 0, 0]),
    ("H", [1, 2, -2, -2, 0, 0, 0, 0]),
    ("F", [-1, -2, 4, 2, 0, 0, 0, 0]),
    ("Pa", [1, -1, -2, 0, 0, 0, 0, 0]),
];

impl Unit {
    /// `factor(.factor)*(/factor(.factor)*)?`, a factor being a symbol with
    /// an optional integer exponent (`m2`, `s-1`).
    pub fn parse(name: &'static str) -> Result<Self, String> {
        let (numerator, denominator) = match name.split_once('/') {
            Some((n, d)) => (n, Some(d)),
            None => (name, None),
        };
        let mut exponents = [0; 8];
        for (part, sign) in [(Some(numerator), 1), (denominator, -1)] {
            let Some(part) = part else { continue };
            if part.contains('/') {
                return Err("more than one '/'".into());
            }
            for factor in part.split('.') {
                let digits = factor.find(|c: char| c == '-' || c.is_ascii_digit()).filter(|&i| i > 0);
                let (symbol, power) = match digits {
                    Some(i) => {
                        let power: i32 = factor[i..]
                            .parse()
                            .map_err(|_| format!("exponent \"{}\" is not an integer", &factor[i..]))?;
                        (&factor[..i], power)
                    }
                    None => (factor, 1),
                };
                let (_, base) = SYMBOLS
                    .iter()
                    .find(|(s, _)| *s == symbol)
                    .ok_or_else(|| format!("\"{symbol}\" is not a known SI symbol"))?;
                for (e, b) in exponents.iter_mut().zip(base) {
                    *e += sign * power * b;
                }
            }
        }
        Ok(Self { name, exponents })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_units_reduce_to_base_units() {
        let exp = |s| Unit::parse(s).unwrap().exponents;
        assert_eq!(exp("N.s/m"), [1, 0, -1, 0, 0, 0, 0, 0]);
        assert_eq!(exp("kg.m2"), [1, 2, 0, 0, 0, 0, 0, 0]);
        assert_eq!(exp("m/s2"), [0, 1, -2, 0, 0, 0, 0, 0]);
        assert_eq!(exp("1/m"), [0, -1, 0, 0, 0, 0, 0, 0]);
        // Torque per current and EMF per angular speed are the same dimension
        // apart from the radian.
        assert_eq!(exp("N.m/A"), [1, 2, -2, -1, 0, 0, 0, 0]);
        assert_eq!(exp("V.s/rad"), [1, 2, -2, -1, 0, 0, 0, -1]);
        assert_eq!(exp("Ohm"), exp("V/A"));
        assert_eq!(exp("W"), exp("J/s"));
        assert_eq!(exp("s-1"), exp("Hz"));
    }

    #[test]
    fn unknown_units_are_errors() {
        for bad in ["km/h", "", "m//s", "m/s/s", "N.", "m2x"] {
            assert!(Unit::parse(bad).is_err(), "{bad}");
        }
    }
}
