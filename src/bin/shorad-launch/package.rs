//! The packaging step: modelDescription.xml from the variable table, the documentation, and
//! the cdylib, zipped into ShoradLaunch.fmu (paths with '/' only).

use std::io::Write;
use std::path::Path;

use shorad_launch::fmu::description::model_description;
use shorad_launch::fmu::variables::VARIABLES;
use shorad_launch::fmu::MODEL_IDENTIFIER;
use zip::write::SimpleFileOptions;

/// Writes the FMU at `fmu` from the shared library at `so`; returns the model description XML.
pub fn build(so: &Path, fmu: &Path) -> Result<String, Box<dyn std::error::Error>> {
    let now = humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string();
    let xml = model_description(&now).to_xml()?;
    let binary = std::fs::read(so).map_err(|e| format!("cannot read {}: {e}", so.display()))?;
    if let Some(dir) = fmu.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let mut zip = zip::ZipWriter::new(std::fs::File::create(fmu)?);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let doc = documentation();
    let files: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), &binary),
        ("documentation/index.html".into(), doc.as_bytes()),
    ];
    for (name, data) in files {
        zip.start_file(name, opts.unix_permissions(0o644))?;
        zip.write_all(data)?;
    }
    zip.finish()?;
    Ok(xml)
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// documentation/index.html: the model, its variables, and how to use it.
fn documentation() -> String {
    let mut rows = String::new();
    for (vr, v) in VARIABLES.iter().enumerate() {
        let start = v.start.map_or(String::new(), |s| s.to_string());
        let range = v.range.map_or(String::new(), |r| r.to_string());
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{start}</td><td>{range}</td><td>{}</td></tr>\n",
            v.name, v.causality, v.variability, escape(v.unit), escape(v.description)
        );
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{MODEL_IDENTIFIER}</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:auto}}td,th{{padding:2px 8px;border-bottom:1px solid #ddd;text-align:left}}</style></head>
<body>
<h1>{MODEL_IDENTIFIER} — launch dynamics of a short-range air-defence missile from a stand</h1>
<p>An FMI 2.0 Co-Simulation FMU of the first launch stage of an RBS-70 class missile. The stand
rests on two leg spring-dampers (front and rear); the sight and launch tube are hinged on it with a
torsion spring-damper; the missile, whose mass and inertia fall as its booster burns, slides along
the tube under thrust and leaves it after about 0.05 s and 1.1 m at about 49 m/s. Its recoil sets the
stand and sight vibrating (about 4 Hz, damped out in 2 to 3 s). Three phases: held on the rear stop,
moving in the tube, left the tube; the release and the exit are located inside the communication
step by an embedded Tsitouras 5(4) Runge-Kutta solver with dense output.</p>
<h2>Use</h2>
<ul>
<li>Set parameters (causality parameter) before <code>fmi2ExitInitializationMode</code>; every
parameter has a physical range and a value outside it is refused with fmi2Error.</li>
<li>The tolerance given to <code>fmi2SetupExperiment</code> is the solver's relative tolerance
(default 1e-6). Each <code>fmi2DoStep</code> integrates exactly to the end of the step.</li>
<li>Ground displacement under the legs is an input (<code>ground.y1</code>, <code>ground.y2</code>)
with its rate (<code>ground.v1</code>, <code>ground.v2</code>), held constant over a step.</li>
<li>FMU states can be saved, restored and serialized. Log categories: logEvents (release, exit),
logCalls, logStatusWarning, logStatusError, logStatusFatal.</li>
<li>Example with fmpy: <code>fmpy.simulate_fmu("{MODEL_IDENTIFIER}.fmu", stop_time=3, output_interval=1e-3)</code>.</li>
</ul>
<h2>Variables</h2>
<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>
{rows}</table>
</body></html>
"#
    )
}
