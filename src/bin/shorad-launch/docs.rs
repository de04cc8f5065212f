//! The FMU's documentation/index.html, rendered at packaging time from the project's Markdown
//! (docs/using.md, docs/physics.md): CommonMark with GitHub's tables and math, the math as
//! MathML, which browsers render without scripts or network.

use pulldown_cmark::{html, CowStr, Event, Options, Parser, Tag};
use pulldown_latex::{config::DisplayMode, RenderConfig, Storage};

/// The documents, in the order the page shows them.
const DOCUMENTS: [(&str, &str); 2] = [
    ("docs/using.md", include_str!("../../../docs/using.md")),
    ("docs/physics.md", include_str!("../../../docs/physics.md")),
];

/// LaTeX to MathML. A formula that does not parse is an error: the page must not show
/// half-rendered math.
fn mathml(tex: &str, display: DisplayMode, doc: &str) -> Result<String, String> {
    let storage = Storage::new();
    let events: Vec<_> = pulldown_latex::Parser::new(tex, &storage).collect();
    if let Some(Err(e)) = events.iter().find(|e| e.is_err()) {
        return Err(format!("{doc}: the formula `{tex}` does not parse: {e}"));
    }
    let mut out = String::new();
    let config = RenderConfig {
        display_mode: display,
        ..Default::default()
    };
    pulldown_latex::push_mathml(&mut out, events.into_iter(), config)
        .map_err(|e| format!("{doc}: rendering `{tex}`: {e}"))?;
    Ok(out)
}

/// The id of a document's section on the page.
fn section_id(name: &str) -> String {
    name.trim_end_matches(".md").replace('/', "-")
}

/// A link to one of the documents (`physics.md`, `physics.md#anchor`) as a link into the page.
fn page_link(dest: &str) -> Option<String> {
    let (file, anchor) = dest.split_once('#').unwrap_or((dest, ""));
    let (name, _) = DOCUMENTS
        .iter()
        .find(|(name, _)| !file.is_empty() && name.ends_with(file))?;
    Some(if anchor.is_empty() {
        format!("#{}", section_id(name))
    } else {
        format!("#{anchor}")
    })
}

/// Gives every heading the id GitHub gives it (lower case, punctuation dropped, spaces as
/// hyphens), so that the documents' `#anchor` links work on the page too.
fn add_heading_ids(events: &mut [Event<'_>]) {
    for i in 0..events.len() {
        if !matches!(&events[i], Event::Start(Tag::Heading { id: None, .. })) {
            continue;
        }
        let mut text = String::new();
        for e in &events[i + 1..] {
            match e {
                Event::Text(t) | Event::Code(t) => text.push_str(t),
                Event::End(_) => break,
                _ => {}
            }
        }
        let slug: String = text
            .to_lowercase()
            .chars()
            .filter(|c| c.is_alphanumeric() || *c == ' ' || *c == '-' || *c == '_')
            .map(|c| if c == ' ' { '-' } else { c })
            .collect();
        if let Event::Start(Tag::Heading { id, .. }) = &mut events[i] {
            *id = Some(CowStr::from(slug));
        }
    }
}

/// One Markdown document as HTML.
fn render(doc: &str, markdown: &str) -> Result<String, String> {
    let options =
        Options::ENABLE_TABLES | Options::ENABLE_MATH | Options::ENABLE_HEADING_ATTRIBUTES;
    let mut events = Vec::new();
    for event in Parser::new_ext(markdown, options) {
        events.push(match event {
            Event::InlineMath(tex) => {
                Event::InlineHtml(CowStr::from(mathml(&tex, DisplayMode::Inline, doc)?))
            }
            Event::DisplayMath(tex) => {
                Event::Html(CowStr::from(mathml(&tex, DisplayMode::Block, doc)?))
            }
            // Links between the documents point into the page.
            Event::Start(Tag::Link {
                link_type,
                dest_url,
                title,
                id,
            }) => Event::Start(Tag::Link {
                link_type,
                dest_url: page_link(&dest_url).map_or(dest_url, CowStr::from),
                title,
                id,
            }),
            other => other,
        });
    }
    add_heading_ids(&mut events);
    let mut out = String::new();
    html::push_html(&mut out, events.into_iter());
    Ok(out)
}

/// documentation/index.html: every document of `DOCUMENTS` on one page.
pub fn index_html(title: &str, figure: Option<&str>) -> Result<String, String> {
    let mut body = String::new();
    if let Some(file) = figure {
        body += &format!(
            "<section id=\"figure\">\n<h1>The default launch</h1>\n<p>The default RBS-70 launch (rtol 1e-10, outputs every 1 ms): stand and sight pitch, the stand's vertical acceleration, the missile's travel and speed in the tube, and the leg forces; the whole run on the left, its first 0.1 s on the right, release and exit marked.</p>\n<img src=\"{file}\" alt=\"the default launch\" style=\"max-width:100%\">\n</section>\n<hr>\n"
        );
    }
    body += "<p>The parameter sets shipped with this FMU (FMI-LS-REF): <a href=\"fmi-ls-ref.html\">fmi-ls-ref.html</a>.</p>\n<hr>\n";
    for (name, markdown) in DOCUMENTS {
        body += &format!("<section id=\"{}\">\n", section_id(name));
        body += &render(name, markdown)?;
        body += "</section>\n<hr>\n";
    }
    Ok(page(title, &body))
}

/// documentation/fmi-ls-ref.html: the parameter sets under extra/org.fmi-standard.fmi-ls-ref/,
/// each with its description and the sources of its numbers (its header comment).
pub fn parameter_sets_html(presets: &[crate::presets::Preset]) -> String {
    let escape = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
    };
    let mut body = String::from(
        "<h1>Parameter sets</h1>\n<p>Each file is an SSP 1.0 parameter values file (.ssv) listed in <code>extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml</code> with role <code>parameter</code>: applied as it is, it sets the FMU's parameters of the same names. The first is the FMU's start values.</p>\n",
    );
    for p in presets {
        let header = p
            .ssv
            .split_once("<!--")
            .and_then(|(_, rest)| rest.split_once("-->"))
            .map_or("", |(comment, _)| comment);
        body += &format!(
            "<h2 id=\"{0}\"><a href=\"../extra/org.fmi-standard.fmi-ls-ref/{0}.ssv\">{0}.ssv</a></h2>\n<p>{1}</p>\n<pre>{2}</pre>\n",
            p.name,
            escape(p.description),
            escape(header.trim_matches('\n'))
        );
    }
    page("Parameter sets", &body)
}

/// An HTML page of `body`, in the documentation's style.
fn page(title: &str, body: &str) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{title}</title>
<style>
body{{font-family:sans-serif;max-width:62em;margin:auto;padding:0 1em;line-height:1.45}}
table{{border-collapse:collapse;margin:0.5em 0}}td,th{{padding:2px 8px;border-bottom:1px solid #ddd;text-align:left;vertical-align:top}}
code{{background:#f4f4f4;padding:0 2px}}pre{{background:#f4f4f4;padding:0.5em;overflow-x:auto}}
math[display=block]{{margin:0.6em 0;overflow-x:auto}}
</style></head>
<body>
{body}</body></html>
"#
    )
}
