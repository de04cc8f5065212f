//! The study spec (TOML): which parameters and ground inputs vary, and how; the default study;
//! the reproducible draws.
//!
//! ```toml
//! [parameters."motor.F"]
//! distribution = "normal"      # "normal", "log-normal" or "uniform"
//! cv = 0.03                    # or sd = 537; mean defaults to the preset's value
//! min = 16000                  # optional bounds: the distribution truncated to [min, max]
//!
//! [parameters."launch.elevation"]
//! distribution = "uniform"     # uniform: min and max only
//! min = 0.4
//! max = 0.6
//!
//! [ground."ground.y1"]         # a ground offset under the front leg, held from t = 0
//! distribution = "normal"
//! sd = 0.005
//! ```
//! Normal and log-normal take the mean and standard deviation of the value itself (the
//! log-normal's μ, σ follow from them). Bounds truncate: a value outside is drawn again, never
//! clipped. Sample `i` of seed `s` draws from its own ChaCha8 stream (`s`, stream `i`), so it
//! is the same whatever the number of samples or threads.

use std::collections::BTreeMap;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, LogNormal, Normal, Uniform};
use serde::{Deserialize, Serialize};
use shorad_launch::fmu::variables::{value_reference, Access, VARIABLES};

/// A study: the distribution of each varied parameter and ground input.
#[derive(Clone, Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    #[serde(default)]
    pub parameters: BTreeMap<String, Vary>,
    #[serde(default)]
    pub ground: BTreeMap<String, Vary>,
}

/// How one value varies.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Vary {
    pub distribution: Kind,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mean: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sd: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cv: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max: Option<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    Normal,
    LogNormal,
    Uniform,
}

const fn relative(distribution: Kind, cv: f64) -> Vary {
    Vary {
        distribution,
        mean: None,
        sd: None,
        cv: Some(cv),
        min: None,
        max: None,
    }
}

/// The default study (docs/dispersion.md): typical manufacturing and set-up tolerances about
/// the preset's values, one standard deviation each.
pub fn default_spec() -> Spec {
    let normal = |cv| relative(Kind::Normal, cv);
    let log_normal = |cv| relative(Kind::LogNormal, cv);
    let parameters = [
        ("motor.F", normal(0.03)),
        ("missile.m0", normal(0.01)),
        ("stand.m", normal(0.02)),
        ("sight.m", normal(0.02)),
        ("legs.k1", log_normal(0.10)),
        ("legs.k2", log_normal(0.10)),
        ("legs.c1", log_normal(0.20)),
        ("legs.c2", log_normal(0.20)),
        ("sight.k", log_normal(0.05)),
        ("sight.c", log_normal(0.20)),
        (
            "launch.elevation",
            Vary {
                sd: Some(1f64.to_radians()),
                cv: None,
                ..normal(0.0)
            },
        ),
    ];
    Spec {
        parameters: parameters
            .into_iter()
            .map(|(n, v)| (n.to_string(), v))
            .collect(),
        ground: BTreeMap::new(),
    }
}

/// The distribution of one value, resolved.
#[derive(Clone, Copy, Debug)]
enum Dist {
    Normal(Normal<f64>),
    LogNormal(LogNormal<f64>),
    Uniform(Uniform<f64>),
}

/// One varied value: its value reference, distribution and truncation bounds.
#[derive(Clone, Copy, Debug)]
pub struct Draw {
    pub vr: u32,
    dist: Dist,
    lo: f64,
    hi: f64,
}

/// How many draws a truncated distribution may take for one value.
const MAX_TRIES: usize = 10_000;

impl Draw {
    fn sample(&self, rng: &mut ChaCha8Rng, name: &str) -> Result<f64, String> {
        for _ in 0..MAX_TRIES {
            let x = match &self.dist {
                Dist::Normal(d) => d.sample(rng),
                Dist::LogNormal(d) => d.sample(rng),
                Dist::Uniform(d) => d.sample(rng),
            };
            if x >= self.lo && x <= self.hi {
                return Ok(x);
            }
        }
        Err(format!(
            "{name}: {MAX_TRIES} draws in a row fell outside [{}, {}]: the bounds hold almost \
             none of the distribution",
            self.lo, self.hi
        ))
    }
}

/// The spec of a study: its resolved form (every mean explicit, for study.toml) and its draws
/// in value-reference order. `base(vr)` is a value's value in the preset.
pub fn resolve(spec: &Spec, base: impl Fn(u32) -> f64) -> Result<(Spec, Vec<Draw>), String> {
    let mut resolved = Spec::default();
    let mut draws = Vec::new();
    for (ground, table) in [(false, &spec.parameters), (true, &spec.ground)] {
        for (name, vary) in table {
            let fail = |m: &str| format!("study spec, {name}: {m}");
            let vr = value_reference(name).ok_or_else(|| fail("not a variable of ShoradLaunch"))?;
            let kind = VARIABLES[vr as usize].access;
            match (ground, kind) {
                (false, Access::Param(..)) => {}
                (true, Access::Input(..)) if name.starts_with("ground.y") => {}
                (false, _) => return Err(fail("not a parameter (ground inputs go under [ground])")),
                (true, _) => {
                    return Err(fail(
                        "[ground] takes ground.y1 and ground.y2 (an offset held from t = 0; its rate is zero)",
                    ))
                }
            }
            let (v, dist) = distribution(vary, base(vr)).map_err(|m| fail(&m))?;
            let lo = v.min.unwrap_or(f64::NEG_INFINITY);
            let hi = v.max.unwrap_or(f64::INFINITY);
            draws.push(Draw { vr, dist, lo, hi });
            let into = if ground {
                &mut resolved.ground
            } else {
                &mut resolved.parameters
            };
            into.insert(name.clone(), v);
        }
    }
    draws.sort_by_key(|d| d.vr);
    Ok((resolved, draws))
}

/// The resolved spec of one value (mean explicit) and its distribution.
fn distribution(v: &Vary, base: f64) -> Result<(Vary, Dist), String> {
    let finite = |x: Option<f64>, what: &str| match x {
        Some(x) if !x.is_finite() => Err(format!("{what} = {x} is not a finite number")),
        _ => Ok(()),
    };
    for (x, what) in [
        (v.mean, "mean"),
        (v.sd, "sd"),
        (v.cv, "cv"),
        (v.min, "min"),
        (v.max, "max"),
    ] {
        finite(x, what)?;
    }
    if let (Some(lo), Some(hi)) = (v.min, v.max) {
        if lo >= hi {
            return Err(format!("min = {lo} is not below max = {hi}"));
        }
    }
    if v.distribution == Kind::Uniform {
        let (Some(lo), Some(hi)) = (v.min, v.max) else {
            return Err("a uniform distribution needs min and max".into());
        };
        if v.mean.is_some() || v.sd.is_some() || v.cv.is_some() {
            return Err("a uniform distribution takes min and max only".into());
        }
        let d = Uniform::new_inclusive(lo, hi).map_err(|e| e.to_string())?;
        return Ok((*v, Dist::Uniform(d)));
    }
    let mean = v.mean.unwrap_or(base);
    let sd =
        match (v.sd, v.cv) {
            (Some(sd), None) => sd,
            (None, Some(cv)) => cv * mean.abs(),
            _ => return Err(
                "give one of sd and cv (the standard deviation, absolute or relative to the mean)"
                    .into(),
            ),
        };
    if !(sd > 0.0 && sd.is_finite()) {
        return Err(format!("the standard deviation {sd} is not positive"));
    }
    let resolved = Vary {
        mean: Some(mean),
        sd: Some(sd),
        cv: None,
        ..*v
    };
    let dist = if v.distribution == Kind::Normal {
        Dist::Normal(Normal::new(mean, sd).map_err(|e| e.to_string())?)
    } else {
        if mean <= 0.0 {
            return Err(format!(
                "a log-normal value needs a positive mean, not {mean}"
            ));
        }
        // The log's variance and mean for the value's mean and standard deviation.
        let s2 = (1.0 + (sd / mean).powi(2)).ln();
        let mu = mean.ln() - s2 / 2.0;
        Dist::LogNormal(LogNormal::new(mu, s2.sqrt()).map_err(|e| e.to_string())?)
    };
    Ok((resolved, dist))
}

/// The drawn values of sample `index` of `seed`, in the order of `draws`.
pub fn draw(draws: &[Draw], seed: u64, index: u64) -> Result<Vec<f64>, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(index);
    draws
        .iter()
        .map(|d| d.sample(&mut rng, VARIABLES[d.vr as usize].name))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_study_resolves_about_the_default_values() {
        let params = shorad_launch::model::Params::default();
        let base = |vr: u32| match VARIABLES[vr as usize].access {
            Access::Param(get, _) => get(&params),
            _ => 0.0,
        };
        let (resolved, draws) = resolve(&default_spec(), base).unwrap();
        assert_eq!(draws.len(), 11);
        let f = resolved.parameters["motor.F"];
        assert_eq!(f.mean, Some(params.motor_f));
        assert!((f.sd.unwrap() - 0.03 * params.motor_f).abs() < 1e-9);
        // A draw is a function of (seed, index) alone.
        assert_eq!(draw(&draws, 7, 3).unwrap(), draw(&draws, 7, 3).unwrap());
        assert_ne!(draw(&draws, 7, 3).unwrap(), draw(&draws, 7, 4).unwrap());
    }

    #[test]
    fn bad_specs_are_refused_with_the_reason() {
        let one = |toml: &str| {
            let spec: Spec = toml::from_str(toml).map_err(|e| e.to_string())?;
            resolve(&spec, |_| 1.0).map(|_| ())
        };
        for (toml, why) in [
            (
                "[parameters.\"nope\"]\ndistribution = \"normal\"\nsd = 1",
                "not a variable",
            ),
            (
                "[parameters.\"ground.y1\"]\ndistribution = \"normal\"\nsd = 1",
                "not a parameter",
            ),
            (
                "[ground.\"legs.k1\"]\ndistribution = \"normal\"\nsd = 1",
                "[ground] takes",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"gamma\"\nsd = 1",
                "unknown variant",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"normal\"",
                "one of sd and cv",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"normal\"\nsd = 1\ncv = 1",
                "one of sd and cv",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"normal\"\nsd = -1",
                "not positive",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"uniform\"\nmin = 1",
                "needs min and max",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"uniform\"\nmin = 2\nmax = 1",
                "not below",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"log-normal\"\nmean = -1\nsd = 1",
                "positive mean",
            ),
            (
                "[parameters.\"legs.k1\"]\ndistribution = \"normal\"\nsd = 1\nspread = 2",
                "unknown field",
            ),
        ] {
            let e = one(toml).unwrap_err();
            assert!(e.contains(why), "{toml}: {e}");
        }
    }
}
