//! SSP parameter values files (`.ssv`, SSP 1.0 `ssv:ParameterSet`): reading a preset into the
//! launcher's parameters, every entry checked (a parameter of the model, of type Real, in the
//! variable's unit, finite and inside its declared range, not twice).

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use shorad_launch::fmu::variables::{value_reference, Access, VARIABLES};

pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// One parameter value of a set.
#[derive(Clone, Debug, PartialEq)]
pub struct Value {
    pub name: String,
    pub value: f64,
    pub unit: Option<String>,
}

fn attribute(e: &BytesStart, key: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|e| format!("bad attribute: {e}"))?;
        if a.key.as_ref() == key.as_bytes() {
            let v = a
                .unescape_value()
                .map_err(|e| format!("bad attribute {key}: {e}"))?;
            return Ok(Some(v.into_owned()));
        }
    }
    Ok(None)
}

/// The values of an SSV document (`what` names it in messages), checked against the
/// launcher's variable table.
pub fn parse(text: &str, what: &str) -> Result<Vec<Value>, String> {
    let fail = |m: String| format!("{what}: {m}");
    let mut reader = Reader::from_str(text);
    reader.config_mut().trim_text(true);
    let (mut root, mut current, mut out) = (false, None::<String>, Vec::<Value>::new());
    loop {
        let event = reader.read_event().map_err(|e| {
            fail(format!(
                "not well-formed XML at byte {}: {e}",
                reader.buffer_position()
            ))
        })?;
        match event {
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                match name.as_str() {
                    "ssv:ParameterSet" => {
                        if attribute(&e, "version")?.as_deref() != Some("1.0") {
                            return Err(fail("ssv:ParameterSet needs version=\"1.0\"".into()));
                        }
                        if attribute(&e, "xmlns:ssv")?.as_deref() != Some(NS_SSV) {
                            return Err(fail(format!("the ssv prefix must be bound to {NS_SSV}")));
                        }
                        root = true;
                    }
                    _ if !root => {
                        return Err(fail(format!(
                            "<{name}> before ssv:ParameterSet: not an SSV file"
                        )))
                    }
                    "ssv:Parameter" => {
                        let n = attribute(&e, "name")?
                            .ok_or_else(|| fail("a parameter without a name".into()))?;
                        current = Some(n);
                    }
                    "ssv:Real" => {
                        let n = current
                            .clone()
                            .ok_or_else(|| fail("ssv:Real outside ssv:Parameter".into()))?;
                        let raw = attribute(&e, "value")?
                            .ok_or_else(|| fail(format!("{n}: no value")))?;
                        let value: f64 = raw
                            .trim()
                            .parse()
                            .map_err(|_| fail(format!("{n}: value {raw:?} is not a number")))?;
                        let unit = attribute(&e, "unit")?;
                        out.push(
                            check(Value {
                                name: n,
                                value,
                                unit,
                            })
                            .map_err(fail)?,
                        );
                    }
                    "ssv:Integer" | "ssv:Boolean" | "ssv:String" | "ssv:Enumeration"
                    | "ssv:Binary" => {
                        let n = current.clone().unwrap_or_default();
                        return Err(fail(format!(
                            "{n}: {name} given, but every parameter of this model is Real"
                        )));
                    }
                    _ => {}
                }
            }
            Event::End(e) if e.name().as_ref() == b"ssv:Parameter" => current = None,
            Event::Eof => break,
            _ => {}
        }
    }
    if !root {
        return Err(fail("no ssv:ParameterSet element: not an SSV file".into()));
    }
    for (i, v) in out.iter().enumerate() {
        if out[..i].iter().any(|w| w.name == v.name) {
            return Err(fail(format!("{} is set twice", v.name)));
        }
    }
    Ok(out)
}

/// A value the FMU would accept: a parameter of the table, in its unit, inside its range.
pub fn check(v: Value) -> Result<Value, String> {
    let vr = value_reference(&v.name)
        .ok_or_else(|| format!("{} is not a variable of ShoradLaunch", v.name))?;
    let row = &VARIABLES[vr as usize];
    if !matches!(row.access, Access::Param(..)) {
        return Err(format!(
            "{} is not a parameter (it is {})",
            v.name,
            row.causality.as_str()
        ));
    }
    if let Some(u) = &v.unit {
        if u != row.unit {
            return Err(format!("{} is in {}, not {u}", v.name, row.unit));
        }
    }
    if !row.admits(v.value) || !v.value.is_finite() {
        return Err(format!(
            "{} = {} is outside its range [{}, {}]",
            v.name,
            v.value,
            row.min.unwrap_or(f64::NEG_INFINITY),
            row.max.unwrap_or(f64::INFINITY)
        ));
    }
    Ok(v)
}

/// An SSV document (SSP 1.0 `ssv:ParameterSet` called `name`) of `values`, each with its
/// variable's unit, the units defined by their SI base-unit exponents; `comment` (one line per
/// entry) goes into the leading XML comment.
pub fn write(name: &str, comment: &[String], values: &[Value]) -> String {
    use std::fmt::Write as _;
    let esc = |s: &str| quick_xml::escape::escape(s).into_owned();
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!--\n");
    for line in comment {
        // "--" may not appear inside an XML comment.
        let _ = writeln!(out, "  {}", line.replace("--", "- -"));
    }
    let _ = writeln!(
        out,
        "-->\n<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" version=\"1.0\" name=\"{}\">\n  <ssv:Parameters>",
        esc(name)
    );
    let mut units: Vec<&str> = Vec::new();
    for v in values {
        let unit = value_reference(&v.name).map_or("", |vr| VARIABLES[vr as usize].unit);
        let _ = writeln!(
            out,
            "    <ssv:Parameter name=\"{}\">\n      <ssv:Real value=\"{:?}\" unit=\"{}\"/>\n    </ssv:Parameter>",
            esc(&v.name),
            v.value,
            esc(unit)
        );
        if !units.contains(&unit) {
            units.push(unit);
        }
    }
    units.sort_unstable();
    out.push_str("  </ssv:Parameters>\n  <ssv:Units>\n");
    for u in units {
        let b = model_description::BaseUnit::parse(u).unwrap_or_default();
        let exps = [
            ("kg", b.kg),
            ("m", b.m),
            ("s", b.s),
            ("A", b.a),
            ("K", b.k),
            ("mol", b.mol),
            ("cd", b.cd),
            ("rad", b.rad),
        ];
        let attrs: String = exps
            .iter()
            .filter(|(_, e)| *e != 0)
            .map(|(s, e)| format!(" {s}=\"{e}\""))
            .collect();
        let _ = writeln!(
            out,
            "    <ssc:Unit name=\"{}\">\n      <ssc:BaseUnit{attrs}/>\n    </ssc:Unit>",
            esc(u)
        );
    }
    out.push_str("  </ssv:Units>\n</ssv:ParameterSet>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What `write` writes, `parse` reads back: the same names and values.
    #[test]
    fn a_written_set_reads_back() {
        let values: Vec<Value> = [
            ("legs.k1", 3712.345678901234),
            ("g", 9.81),
            ("launch.recoil", 0.4),
        ]
        .iter()
        .map(|(n, v)| Value {
            name: n.to_string(),
            value: *v,
            unit: None,
        })
        .collect();
        let text = write("fit", &["a -- comment".into()], &values);
        let back = parse(&text, "test").unwrap();
        assert_eq!(back.len(), 3);
        for (a, b) in values.iter().zip(&back) {
            assert_eq!((a.name.as_str(), a.value), (b.name.as_str(), b.value));
        }
        assert!(text.contains("<ssc:BaseUnit kg=\"1\" s=\"-2\"/>"), "{text}");
    }
}
