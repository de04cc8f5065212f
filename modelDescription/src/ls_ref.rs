//! The manifest of the layered standard FMI-LS-REF (`org.fmi-standard.fmi-ls-ref`, version
//! 1.0.0-alpha.1): `extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml`, an `fmiReferences`
//! root naming the standard in the `fmi-ls` attributes, and one `Related` per file shipped
//! with the FMU (its URI relative to the manifest, its role, MIME type, description, labels).

use serde::Serialize;

/// The folder of the FMU archive the manifest and its files live in.
pub const DIRECTORY: &str = "extra/org.fmi-standard.fmi-ls-ref";
/// The manifest's name inside `DIRECTORY`.
pub const MANIFEST: &str = "fmi-ls-manifest.xml";
/// The MIME type of an SSP parameter values file (.ssv).
pub const SSV_TYPE: &str = "application/x-ssp-parameter-set";

const NAMESPACE: &str = "http://fmi-standard.org/fmi-ls-manifest";
const NAME: &str = "org.fmi-standard.fmi-ls-ref";
const VERSION: &str = "1.0.0-alpha.1";
const DESCRIPTION: &str =
    "Layered Standard providing information on related files included in an FMU.";

/// The role of a related file (the main roles of the standard's table; sub-roles are not used
/// here).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    Document,
    Requirement,
    Specification,
    Model,
    Parameter,
    System,
    Testcase,
    Experiment,
    Result,
    Method,
    Rationale,
    Report,
    Request,
    Delivery,
    Configuration,
    Signature,
    Other,
}

/// A `Label` of a related file: a name to filter by, and what it means.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Label {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

/// One `Related` file.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Related {
    #[serde(rename = "@type")]
    pub mime: String,
    /// The file's URI, relative to the manifest.
    #[serde(rename = "@source")]
    pub source: String,
    #[serde(rename = "@role")]
    pub role: Role,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "Label", skip_serializing_if = "Vec::is_empty")]
    pub labels: Vec<Label>,
}

/// The manifest.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct FmiReferences {
    pub related: Vec<Related>,
}

#[derive(Serialize)]
#[serde(rename = "fmiReferences")]
struct Document<'a> {
    #[serde(rename = "@xmlns:fmi-ls")]
    namespace: &'static str,
    #[serde(rename = "@fmi-ls:fmi-ls-name")]
    name: &'static str,
    #[serde(rename = "@fmi-ls:fmi-ls-version")]
    version: &'static str,
    #[serde(rename = "@fmi-ls:fmi-ls-description")]
    description: &'static str,
    #[serde(rename = "Related")]
    related: &'a [Related],
}

impl FmiReferences {
    /// The manifest as XML, with declaration and indentation.
    pub fn to_xml(&self) -> Result<String, quick_xml::SeError> {
        crate::xml_document(&Document {
            namespace: NAMESPACE,
            name: NAME,
            version: VERSION,
            description: DESCRIPTION,
            related: &self.related,
        })
    }
}
