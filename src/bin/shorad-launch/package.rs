//! The packaging step: the model description from the variable table, the documentation
//! (rendered from docs/), and the cdylib, zipped into an FMU by the generic layer.

use std::path::{Path, PathBuf};

use shorad_launch::fmu::{Launcher, MODEL_IDENTIFIER};

/// Where the packaged files are: target/fmu and the two FMUs in it.
pub struct Packaged {
    pub out: PathBuf,
    pub fmu2: PathBuf,
    pub fmu3: PathBuf,
}

/// Builds the library and packages target/fmu/ShoradLaunch.fmu (FMI 2.0),
/// ShoradLaunch-fmi3.fmu (FMI 3.0), their model descriptions and the .ssp; `say` reports what
/// was written.
pub fn all(say: &dyn Fn(String)) -> Result<Packaged, Box<dyn std::error::Error>> {
    let exe = std::env::current_exe()?;
    let profile_dir = exe.parent().ok_or("no executable directory")?;
    let out = profile_dir
        .parent()
        .ok_or("no target directory")?
        .join("fmu");
    let so = build_cdylib(profile_dir)?;
    let figure = default_figure()?;
    let fmu2 = out.join(format!("{MODEL_IDENTIFIER}.fmu"));
    let xml = build(Fmi::V2, &so, &fmu2, &figure)?;
    std::fs::write(out.join("modelDescription.xml"), &xml)?;
    let fmu3 = out.join(format!("{MODEL_IDENTIFIER}-fmi3.fmu"));
    let xml3 = build(Fmi::V3, &so, &fmu3, &figure)?;
    std::fs::write(out.join("modelDescription-fmi3.xml"), &xml3)?;
    let ssp = out.join(format!("{MODEL_IDENTIFIER}.ssp"));
    build_ssp(&fmu2, &ssp, "rbs70")?;
    say(format!(
        "packaged {}\npackaged {}\npackaged {}",
        fmu2.display(),
        fmu3.display(),
        ssp.display()
    ));
    Ok(Packaged { out, fmu2, fmu3 })
}

/// Packages both FMUs (quietly) and unpacks the FMI 2.0 one's binary: the FMU and the binary
/// the analysis commands run.
pub fn fmi2_binary() -> Result<(PathBuf, PathBuf), Box<dyn std::error::Error>> {
    let packaged = all(&|_| {})?;
    let binary = unpack_binary(
        &packaged.fmu2,
        fmi::package::FMI2_PLATFORM,
        &packaged.out.join("unpacked"),
    )?;
    Ok((packaged.fmu2, binary))
}

/// Extracts the binary from the FMU, so that the run uses what was packaged.
pub fn unpack_binary(fmu: &Path, platform: &str, dir: &Path) -> Result<PathBuf, String> {
    let fail = |e: &dyn std::fmt::Display| format!("cannot unpack {}: {e}", fmu.display());
    let file = std::fs::File::open(fmu).map_err(|e| fail(&e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| fail(&e))?;
    let name = format!("binaries/{platform}/{MODEL_IDENTIFIER}.so");
    let mut entry = zip.by_name(&name).map_err(|e| fail(&e))?;
    let path = dir.join(&name);
    std::fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| fail(&e))?;
    let mut to = std::fs::File::create(&path).map_err(|e| fail(&e))?;
    std::io::copy(&mut entry, &mut to).map_err(|e| fail(&e))?;
    Ok(path)
}

/// Builds the cdylib (`cargo run` builds only the rlib the binary links) with the same cargo
/// and profile as this binary; a no-op when it is up to date.
fn build_cdylib(profile_dir: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| env!("CARGO").to_string());
    let mut cmd = std::process::Command::new(cargo);
    cmd.args(["build", "--quiet", "--lib", "--manifest-path"])
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"));
    if !cfg!(debug_assertions) {
        cmd.arg("--release");
    }
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run cargo to build the FMU library: {e}"))?;
    if !status.success() {
        return Err(format!("building the FMU library failed: {status}"));
    }
    Ok(profile_dir.join("libshorad_launch.so"))
}

/// The FMI version of an FMU to build.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

/// Writes the FMU of `version` at `fmu` from the shared library at `so` (the same binary
/// serves both versions), with `figure` (SVG) in its documentation; returns the model
/// description XML.
pub fn build(
    version: Fmi,
    so: &Path,
    fmu: &Path,
    figure: &str,
) -> Result<String, Box<dyn std::error::Error>> {
    let now = humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string();
    let (xml, platform) = match version {
        Fmi::V2 => (
            fmi::fmi2::description::model_description::<Launcher>(&now).to_xml()?,
            fmi::package::FMI2_PLATFORM,
        ),
        Fmi::V3 => (
            fmi::fmi3::description::model_description::<Launcher>(&now).to_xml()?,
            fmi::package::FMI3_PLATFORM,
        ),
    };
    let doc = crate::docs::index_html(MODEL_IDENTIFIER, Some("launch.svg"))?;
    let sets_doc = crate::docs::parameter_sets_html(crate::presets::PRESETS);
    let sets = fmi::package::parameter_sets(&parameter_sets())?;
    let binary = std::fs::read(so).map_err(|e| format!("cannot read {}: {e}", so.display()))?;
    let mut files: Vec<(&str, &[u8])> = vec![
        ("documentation/index.html", doc.as_bytes()),
        ("documentation/launch.svg", figure.as_bytes()),
        ("documentation/fmi-ls-ref.html", sets_doc.as_bytes()),
    ];
    files.extend(sets.iter().map(|(n, t)| (n.as_str(), t.as_bytes())));
    fmi::package::write_fmu(fmu, &xml, MODEL_IDENTIFIER, platform, &binary, &files)?;
    Ok(xml)
}

/// The presets, as the FMU ships them (FMI-LS-REF parameter sets; the first is the default).
fn parameter_sets() -> Vec<fmi::package::ParameterSet<'static>> {
    let presets = crate::presets::PRESETS.iter().enumerate();
    presets
        .map(|(i, p)| fmi::package::ParameterSet {
            name: p.name,
            description: p.description,
            default: i == 0,
            ssv: p.ssv,
        })
        .collect()
}

/// The figure of the default launch, run by the library (the FMU's documentation shows it).
pub fn default_figure() -> Result<String, String> {
    use shorad_launch::fmu::variables::real_outputs;
    use shorad_launch::model::Params;
    use shorad_launch::simulation::summary::Trajectory;
    use shorad_launch::simulation::Simulator;

    let p = Params::default();
    let mut sim = Simulator::new(p, 1e-10, 0.0).map_err(|e| e.to_string())?;
    let getters: Vec<_> = real_outputs()
        .filter_map(|(_, v)| v.access.output().map(|get| (v.name, get)))
        .collect();
    let mut names: Vec<String> = getters.iter().map(|(n, _)| n.to_string()).collect();
    names.push("missile.travelled".into());
    let mut tr = Trajectory::new(1e-3, names);
    for k in 0..=3000 {
        let t = k as f64 * 1e-3;
        sim.advance_to(t).map_err(|e| e.to_string())?;
        let o = sim.outputs();
        let mut row: Vec<f64> = getters.iter().map(|(_, get)| get(&o)).collect();
        row.push(o.missile_x - p.missile_x0);
        tr.push(t, &row);
    }
    let events = crate::launch::events(&tr);
    crate::plot::svg(&tr, &events, "ShoradLaunch: default RBS-70 launch")
}

/// Writes the SSP archive at `ssp`: SystemStructure.ssd with the FMI 2.0 FMU as its one
/// component, the FMU and every preset under resources/, and the preset `bound` as the
/// component's parameter binding (the others are there to bind instead).
pub fn build_ssp(fmu: &Path, ssp: &Path, bound: &str) -> Result<(), Box<dyn std::error::Error>> {
    let binary = std::fs::read(fmu)?;
    let ssd = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="{MODEL_IDENTIFIER}">
  <ssd:System name="launch" description="The launcher on its stand, parameterised by a preset of presets/">
    <ssd:Elements>
      <ssd:Component name="launcher" type="application/x-fmu-sharedlibrary" source="resources/{MODEL_IDENTIFIER}.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding type="application/x-ssp-parameter-set" source="resources/{bound}.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="3"/>
</ssd:SystemStructureDescription>
"#
    );
    let fmu_name = format!("resources/{MODEL_IDENTIFIER}.fmu");
    let presets: Vec<(String, &str)> = crate::presets::PRESETS
        .iter()
        .map(|p| (format!("resources/{}.ssv", p.name), p.ssv))
        .collect();
    let mut files: Vec<(&str, &[u8])> = vec![
        ("SystemStructure.ssd", ssd.as_bytes()),
        (&fmu_name, &binary),
    ];
    files.extend(presets.iter().map(|(n, t)| (n.as_str(), t.as_bytes())));
    fmi::package::write_zip(ssp, &files)
}
