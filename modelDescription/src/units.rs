//! `UnitDefinitions`: units with their SI base-unit exponents and display units.

use serde::Serialize;

#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit")]
    pub units: Vec<Unit>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit")]
    pub base: BaseUnit,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty")]
    pub display: Vec<DisplayUnit>,
}

/// Exponents of the SI base units (zero ones are left out).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    pub kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    pub m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    pub s: i32,
    #[serde(rename = "@A", skip_serializing_if = "is_zero")]
    pub a: i32,
    #[serde(rename = "@K", skip_serializing_if = "is_zero")]
    pub k: i32,
    #[serde(rename = "@mol", skip_serializing_if = "is_zero")]
    pub mol: i32,
    #[serde(rename = "@cd", skip_serializing_if = "is_zero")]
    pub cd: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    pub rad: i32,
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor")]
    pub factor: f64,
    #[serde(rename = "@offset")]
    pub offset: f64,
}

impl BaseUnit {
    /// Parses a unit name of the form used here ("kg.m2", "N.m.s/rad", "m/s2", "1"):
    /// factors separated by '.', an optional '/' before the denominator's factors, each
    /// factor a symbol with an optional integer exponent. N is kg.m/s2.
    pub fn parse(name: &str) -> Option<BaseUnit> {
        let mut b = BaseUnit::default();
        let (num, den) = match name.split_once('/') {
            Some((n, d)) => (n, Some(d)),
            None => (name, None),
        };
        for (part, sign) in [(num, 1), (den.unwrap_or(""), -1)] {
            for factor in part.split('.').filter(|f| !f.is_empty() && *f != "1") {
                let split = factor
                    .find(|c: char| c.is_ascii_digit() || c == '-')
                    .unwrap_or(factor.len());
                let (sym, exp) = factor.split_at(split);
                let e: i32 = if exp.is_empty() { 1 } else { exp.parse().ok()? };
                b.add(sym, sign * e)?;
            }
        }
        Some(b)
    }

    fn add(&mut self, symbol: &str, e: i32) -> Option<()> {
        match symbol {
            "kg" => self.kg += e,
            "m" => self.m += e,
            "s" => self.s += e,
            "A" => self.a += e,
            "K" => self.k += e,
            "mol" => self.mol += e,
            "cd" => self.cd += e,
            "rad" => self.rad += e,
            "N" => {
                self.kg += e;
                self.m += e;
                self.s -= 2 * e;
            }
            _ => return None,
        }
        Some(())
    }
}

#[cfg(test)]
mod tests {
    use super::BaseUnit;

    #[test]
    fn parses_the_units_of_the_interface() {
        let n_m_s_rad = BaseUnit::parse("N.m.s/rad").unwrap();
        assert_eq!(
            (n_m_s_rad.kg, n_m_s_rad.m, n_m_s_rad.s, n_m_s_rad.rad),
            (1, 2, -1, -1)
        );
        let inertia = BaseUnit::parse("kg.m2").unwrap();
        assert_eq!((inertia.kg, inertia.m), (1, 2));
        let acc = BaseUnit::parse("m/s2").unwrap();
        assert_eq!((acc.m, acc.s), (1, -2));
        assert_eq!(BaseUnit::parse("1").unwrap(), BaseUnit::default());
        assert!(BaseUnit::parse("furlong").is_none());
    }
}
