//! The parameter sets of presets/ (built into the binary) and of files, and `--set` values:
//! resolved to the launcher's parameters, every value checked as the FMU would (name, unit,
//! range), and the relations between parameters checked before anything runs.

use shorad_launch::model::{Params, PARAMS};

use crate::ssv::{self, Value};

/// A preset of presets/: its name, one line on what it is, and the .ssv file.
pub struct Preset {
    pub name: &'static str,
    pub description: &'static str,
    pub ssv: &'static str,
}

/// The presets of presets/ (the first is the FMU's start values).
pub const PRESETS: &[Preset] = &[
    Preset {
        name: "rbs70",
        description: "RBS-70 launcher on its stand: the paper-calibrated default set (the FMU's start values)",
        ssv: include_str!("../../../presets/rbs70.ssv"),
    },
    Preset {
        name: "rbs70-closed-tube",
        description: "rbs70 with the whole thrust reaction on the launcher (recoil share 1)",
        ssv: include_str!("../../../presets/rbs70-closed-tube.ssv"),
    },
    Preset {
        name: "stinger-class",
        description: "a Stinger-class missile on the RBS-70 stand (its exit speed and travel assumed, the thrust derived from them)",
        ssv: include_str!("../../../presets/stinger-class.ssv"),
    },
    Preset {
        name: "piorun-class",
        description: "a GROM/Piorun-class missile on the RBS-70 stand (its exit speed and travel assumed, the thrust derived from them)",
        ssv: include_str!("../../../presets/piorun-class.ssv"),
    },
    Preset {
        name: "mistral-class",
        description: "a Mistral-class missile on the RBS-70 stand (its exit speed and travel assumed, the thrust derived from them)",
        ssv: include_str!("../../../presets/mistral-class.ssv"),
    },
];

/// The values of a preset name or an .ssv file.
pub fn load(preset: &str) -> Result<Vec<Value>, String> {
    if let Some(p) = PRESETS.iter().find(|p| p.name == preset) {
        return ssv::parse(p.ssv, &format!("preset {}", p.name));
    }
    if preset.ends_with(".ssv") || preset.contains('/') {
        let text = std::fs::read_to_string(preset)
            .map_err(|e| format!("cannot read the parameter set {preset}: {e}"))?;
        return ssv::parse(&text, preset);
    }
    let known: Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
    Err(format!(
        "unknown preset {preset:?} (known: {}; or give an .ssv file)",
        known.join(", ")
    ))
}

/// One `--set NAME=VALUE`.
fn parse_set(s: &str) -> Result<Value, String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("--set {s:?}: expected NAME=VALUE"))?;
    let v: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("--set {s:?}: {value:?} is not a number"))?;
    ssv::check(Value {
        name: name.trim().to_string(),
        value: v,
        unit: None,
    })
    .map_err(|e| format!("--set {s:?}: {e}"))
}

/// The values to set on the FMU (preset, then `--set`, later ones winning) and the
/// parameters they make, whose relations hold.
pub fn resolve(preset: Option<&str>, sets: &[String]) -> Result<(Vec<Value>, Params), String> {
    let mut values = match preset {
        Some(p) => load(p)?,
        None => Vec::new(),
    };
    for s in sets {
        values.push(parse_set(s)?);
    }
    let mut params = Params::default();
    for v in &values {
        let spec = PARAMS
            .iter()
            .find(|p| p.name == v.name)
            .ok_or_else(|| format!("{} is not a parameter", v.name))?;
        (spec.set)(&mut params, v.value);
    }
    params.validate().map_err(|e| e.to_string())?;
    Ok((values, params))
}
