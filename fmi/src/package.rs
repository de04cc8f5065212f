//! Packaging an FMU: the model description, the binary under `binaries/<platform>/`, and any
//! other files (documentation, resources, `extra/`), zipped with '/' paths.

use std::io::Write;
use std::path::Path;

use zip::write::SimpleFileOptions;

/// The platform folder of a Linux x86-64 binary in FMI 2.0 (`linux64`) and FMI 3.0
/// (`x86_64-linux`).
pub const FMI2_PLATFORM: &str = "linux64";
pub const FMI3_PLATFORM: &str = "x86_64-linux";

/// Writes the FMU at `fmu`: `modelDescription.xml` from `xml`, the shared library `binary`
/// as `binaries/<platform>/<identifier>.so`, and `files` (archive path, contents).
pub fn write_fmu(
    fmu: &Path,
    xml: &str,
    identifier: &str,
    platform: &str,
    binary: &[u8],
    files: &[(&str, &[u8])],
) -> Result<(), Box<dyn std::error::Error>> {
    let so = format!("binaries/{platform}/{identifier}.so");
    let mut all = vec![
        ("modelDescription.xml", xml.as_bytes()),
        (so.as_str(), binary),
    ];
    all.extend_from_slice(files);
    write_zip(fmu, &all)
}

/// Writes a zip archive (an FMU, an SSP) of `files` (archive path, contents) at `path`,
/// with '/' paths only.
pub fn write_zip(path: &Path, files: &[(&str, &[u8])]) -> Result<(), Box<dyn std::error::Error>> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path)?);
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, data) in files {
        if name.contains('\\') || name.starts_with('/') || name.split('/').any(|p| p == "..") {
            return Err(format!("archive path {name} is not a relative '/' path").into());
        }
        zip.start_file(*name, opts)?;
        zip.write_all(data)?;
    }
    zip.finish()?;
    Ok(())
}

/// A parameter set shipped with an FMU: an SSP parameter values file (.ssv) and what it is.
pub struct ParameterSet<'a> {
    /// The file's name without `.ssv` (letters, digits, '-', '_', '.').
    pub name: &'a str,
    /// One line for users.
    pub description: &'a str,
    /// Whether its values are the FMU's start values.
    pub default: bool,
    /// The .ssv file.
    pub ssv: &'a str,
}

/// The FMI-LS-REF files of `sets` (archive path, contents): each set under
/// `extra/org.fmi-standard.fmi-ls-ref/<name>.ssv` and the manifest there listing them all
/// with role `parameter`, type `application/x-ssp-parameter-set`, a label `default` on the
/// start values' set.
pub fn parameter_sets(sets: &[ParameterSet]) -> Result<Vec<(String, String)>, String> {
    use model_description::ls_ref::{FmiReferences, Label, Related, Role};
    use model_description::ls_ref::{DIRECTORY, MANIFEST, SSV_TYPE};

    let mut files = Vec::new();
    let mut manifest = FmiReferences::default();
    for set in sets {
        let ok = |c: char| c.is_ascii_alphanumeric() || "-_.".contains(c);
        if set.name.is_empty() || !set.name.chars().all(ok) || set.name.starts_with('.') {
            return Err(format!(
                "parameter set name {:?} is not a plain file name",
                set.name
            ));
        }
        if manifest
            .related
            .iter()
            .any(|r| r.source == format!("{}.ssv", set.name))
        {
            return Err(format!("parameter set {} given twice", set.name));
        }
        manifest.related.push(Related {
            mime: SSV_TYPE.into(),
            source: format!("{}.ssv", set.name),
            role: Role::Parameter,
            description: Some(set.description.into()),
            labels: match set.default {
                true => vec![Label {
                    name: "default".into(),
                    description: Some("the FMU's start values".into()),
                }],
                false => Vec::new(),
            },
        });
        files.push((format!("{DIRECTORY}/{}.ssv", set.name), set.ssv.to_string()));
    }
    let xml = manifest.to_xml().map_err(|e| e.to_string())?;
    files.push((format!("{DIRECTORY}/{MANIFEST}"), xml));
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::{parameter_sets, ParameterSet};

    fn set(name: &str) -> ParameterSet<'_> {
        ParameterSet {
            name,
            description: "d",
            default: false,
            ssv: "<x/>",
        }
    }

    #[test]
    fn a_set_name_must_be_a_plain_file_name_given_once() {
        for bad in ["", "../up", "a/b", ".hidden", "a b", "a\\b"] {
            assert!(parameter_sets(&[set(bad)]).is_err(), "{bad:?}");
        }
        assert!(parameter_sets(&[set("a"), set("a")]).is_err());
        let files = parameter_sets(&[set("a-1"), set("b_2.x")]).unwrap();
        let names: Vec<&str> = files.iter().map(|f| f.0.as_str()).collect();
        assert_eq!(
            names,
            [
                "extra/org.fmi-standard.fmi-ls-ref/a-1.ssv",
                "extra/org.fmi-standard.fmi-ls-ref/b_2.x.ssv",
                "extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml"
            ]
        );
    }
}
