//! No inf, NaN or null in a report: every number of a report (a JSON document, a
//! text table, a CSV row) is checked finite before the report is written, and a
//! report that would hold another is refused (exit 1, naming the quantity): it is
//! a number the run could not compute, not the user's input, which the bounds of
//! the inputs refuse up front (exit 2).

use std::fmt::Display;

use anyhow::anyhow;
use serde_json::Value;

/// `value`, if finite; else an error naming `quantity` (exit 1).
pub fn check(quantity: impl Display, value: f64) -> anyhow::Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(anyhow!(
            "{quantity} is not finite ({value}): the report is not written (a number the run could not compute)"
        ))
    }
}

/// Every `(quantity, value)` finite, of the report `what` (a ride's label, a file).
pub fn all<'a>(what: &str, values: impl IntoIterator<Item = (&'a str, f64)>) -> anyhow::Result<()> {
    for (quantity, value) in values {
        check(format_args!("{what}: {quantity}"), value)?;
    }
    Ok(())
}

/// A JSON report before it is printed. serde_json writes a NaN or an infinity as
/// `null`, so a `null` is refused, except as the value of a key that `optional`
/// names (what a report leaves out on purpose: no steady state, no levelling).
pub fn json(report: &Value, optional: &[&str]) -> anyhow::Result<()> {
    fn walk(v: &Value, path: &mut String, optional: &[&str]) -> anyhow::Result<()> {
        match v {
            Value::Null => Err(anyhow!(
                "{} is not finite (null in the JSON): the report is not written (a number the run could not compute)",
                if path.is_empty() { "the report" } else { path.as_str() }
            )),
            Value::Number(n) => match n.as_f64() {
                Some(x) if !x.is_finite() => check(path.as_str(), x).map(drop),
                _ => Ok(()),
            },
            Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    let len = path.len();
                    path.push_str(&format!("[{i}]"));
                    walk(item, path, optional)?;
                    path.truncate(len);
                }
                Ok(())
            }
            Value::Object(map) => {
                for (key, item) in map {
                    if item.is_null() && optional.contains(&key.as_str()) {
                        continue;
                    }
                    let len = path.len();
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(key);
                    walk(item, path, optional)?;
                    path.truncate(len);
                }
                Ok(())
            }
            Value::Bool(_) | Value::String(_) => Ok(()),
        }
    }
    walk(report, &mut String::new(), optional)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_null_is_named_by_its_path_unless_optional() {
        let v =
            json!([{ "vdv_m_s1_75": 1.0 }, { "vdv_m_s1_75": f64::INFINITY, "levelling": null }]);
        let e = json(&v, &["levelling"]).unwrap_err().to_string();
        assert!(e.contains("[1].vdv_m_s1_75 is not finite"), "{e}");
        assert!(json(&json!({ "a": 1, "levelling": null }), &["levelling"]).is_ok());
        let e = all("ride", [("crest_factor", f64::NAN)]).unwrap_err();
        assert!(e
            .to_string()
            .contains("ride: crest_factor is not finite (NaN)"));
    }
}
