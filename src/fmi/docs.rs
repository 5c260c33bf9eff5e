//! documentation/index.html, generated from the variable table.

use super::variables::UNITS;
use super::{Model, xml};

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page: `body_html` (the model's own text) followed by the variable
/// table and the FMU's capabilities.
pub fn html<M: Model>(body_html: &str) -> String {
    let info = M::INFO;
    let mut rows = String::new();
    for (vr, v) in M::variables().iter().enumerate() {
        let start = v.start.map(|s| format!("{s}")).unwrap_or_default();
        let valid = if v.start.is_some() { v.validity.describe() } else { "" };
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{start}</td><td>{valid}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.causality.as_str(),
            v.variability.as_str(),
            escape(v.unit),
            escape(v.description)
        );
    }
    let units: Vec<&str> = UNITS.iter().map(|(n, _)| *n).collect();
    let e = info.default_experiment;
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto;line-height:1.4}}
table{{border-collapse:collapse}}td,th{{border:1px solid #bbb;padding:0.2em 0.5em;vertical-align:top}}
code{{background:#f4f4f4}}</style></head><body>
<h1>{name}</h1>
<p>{description}</p>
{body_html}
<h2>Variables</h2>
<p>Value references are the row numbers below. Units are SI ({units}).</p>
<table><tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>accepted</th><th>description</th></tr>
{rows}</table>
<h2>FMU</h2>
<ul>
<li>FMI 2.0 Co-Simulation, model identifier <code>{id}</code>, GUID <code>{guid}</code>.</li>
<li>Default experiment: {start} s to {stop} s, step {step} s.</li>
<li>Variable communication step size; input interpolation with derivatives up to order {max_in}; output derivatives up to order {max_out}.</li>
<li>FMU state get/set and serialization; directional derivatives (exact, by forward-mode differentiation).</li>
<li>Needs no resources and no memory callbacks.</li>
</ul>
</body></html>
"#,
        name = escape(info.model_name),
        description = escape(info.description),
        units = units.join(", "),
        id = info.model_identifier,
        guid = xml::guid::<M>(),
        start = e.start_time,
        stop = e.stop_time,
        step = e.step_size,
        max_in = info.max_input_derivative_order,
        max_out = info.max_output_derivative_order,
    )
}
