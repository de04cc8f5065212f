//! The GUID is a hash of the variable table: every change an importer relies on (a name, a
//! value reference, a type, a causality, a variability, a unit, the number of variables)
//! changes it, and the unchanged table gives the FMU's GUID, which the binary, the model
//! description and fmi2Instantiate's check share.

mod api;

use std::collections::HashSet;

use fmi::{Causality, VarKind, Variability};
use shorad_launch::fmu::variables::{Access, Variable, GUID, VARIABLES};

fn guid_of(table: &[Variable]) -> String {
    fmi::token_of(shorad_launch::fmu::MODEL_IDENTIFIER, table)
}

/// The GUID of the table as shipped. Changing it is deliberate: the variable table changed.
const PINNED: &str = "{d7fb93ff-c691-be7a-daa5-f03948bbf73b}";

fn is_guid(s: &str) -> bool {
    let b = s.as_bytes();
    b.len() == 38
        && b[0] == b'{'
        && b[37] == b'}'
        && s[1..37].char_indices().all(|(i, c)| {
            if [8, 13, 18, 23].contains(&i) {
                c == '-'
            } else {
                c.is_ascii_hexdigit() && !c.is_ascii_uppercase()
            }
        })
}

#[test]
fn the_unchanged_table_gives_the_fmus_guid() {
    assert_eq!(guid_of(&VARIABLES), GUID);
    assert_eq!(GUID, PINNED, "the variable table's GUID changed");
    assert!(is_guid(GUID));
    let md = shorad_launch::fmu::model_description("2026-01-01T00:00:00Z");
    assert_eq!(md.guid, GUID, "model description and binary share the GUID");
}

/// Each mutation of the table, named, and the table it gives.
fn mutations() -> Vec<(String, Vec<Variable>)> {
    let base: Vec<Variable> = VARIABLES.to_vec();
    let mut out = Vec::new();
    let mut with = |what: String, f: &dyn Fn(&mut Vec<Variable>)| {
        let mut t = base.clone();
        f(&mut t);
        out.push((what, t));
    };
    for i in 0..base.len() {
        let name = base[i].name;
        with(format!("rename {name}"), &|t| {
            t[i].name = if t[i].name == "renamed" {
                "renamed2"
            } else {
                "renamed"
            }
        });
        with(format!("unit of {name}"), &|t| {
            t[i].unit = if t[i].unit == "furlong" {
                "fathom"
            } else {
                "furlong"
            }
        });
        with(format!("causality of {name}"), &|t| {
            t[i].causality = if t[i].causality == Causality::Local {
                Causality::Output
            } else {
                Causality::Local
            }
        });
        with(format!("variability of {name}"), &|t| {
            t[i].variability = if t[i].variability == Variability::Tunable {
                Variability::Fixed
            } else {
                Variability::Tunable
            }
        });
        with(format!("type of {name}"), &|t| {
            (t[i].kind, t[i].access) = match t[i].access {
                Access::Integer(_) => (VarKind::Float64, Access::Real(|_| 0.0)),
                _ => (VarKind::Int32, Access::Integer(|_| 0)),
            }
        });
        if i + 1 < base.len() {
            // The value references are positions: a swap moves two of them.
            with(format!("swap {name} and {}", base[i + 1].name), &|t| {
                t.swap(i, i + 1)
            });
        }
        with(format!("remove {name}"), &|t| {
            t.remove(i);
        });
    }
    with("append a copy of the last variable".into(), &|t| {
        let last = *t.last().expect("variables");
        t.push(last)
    });
    with("empty table".into(), &|t| t.clear());
    out
}

#[test]
fn every_change_an_importer_relies_on_changes_the_guid() {
    let all = mutations();
    let mut seen: HashSet<String> = HashSet::new();
    seen.insert(GUID.to_string());
    for (what, table) in &all {
        let g = guid_of(table);
        assert!(is_guid(&g), "{what}: {g}");
        assert_ne!(g, GUID, "{what} left the GUID unchanged");
        // Different tables, different GUIDs (swapping two variables of identical type,
        // causality, variability and unit still moves their names' references).
        assert!(
            seen.insert(g.clone()),
            "{what}: GUID {g} collides with another change"
        );
    }
    println!(
        "{} changes of the {}-variable table, {} distinct GUIDs, none equal to the FMU's {GUID}",
        all.len(),
        VARIABLES.len(),
        seen.len() - 1
    );
}

/// A binary built from a changed table refuses the model description of the old one: the
/// exported fmi2Instantiate compares the GUID it is given with its own.
#[test]
fn instantiate_refuses_the_guid_of_a_changed_table() {
    let f = api::exported::fmi2();
    let log = api::Log::new();
    let mut t = VARIABLES.to_vec();
    t[0].unit = "g";
    let other = std::ffi::CString::new(guid_of(&t)).unwrap();
    let cb = log.callbacks();
    // SAFETY: valid strings and callbacks.
    let c = unsafe { (f.instantiate)(c"x".as_ptr(), 1, other.as_ptr(), c"".as_ptr(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(log.last().contains("does not match"), "{}", log.last());
    let c = f.instantiate_with(&log, "x", 1);
    assert!(!c.is_null(), "the unchanged table's GUID is accepted");
    f.free(c);
}
