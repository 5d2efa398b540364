//! Setting a scenario field by its dotted path (`plant.payload`, `controller.kv[1]`,
//! `events[0].mass`) in the scenario's TOML text, so a campaign reaches every field the
//! scenario file has and the scenario's own validation judges the result.

use toml_edit::{DocumentMut, Item, Table, Value};

/// One segment of a path: a key, then zero or more array indices.
struct Segment<'a> {
    key: &'a str,
    indices: Vec<usize>,
}

/// Splits `a.b[2].c` into segments; None when the path is malformed.
fn segments(path: &str) -> Option<Vec<Segment<'_>>> {
    path.split('.')
        .map(|s| {
            let (key, rest) = s.find('[').map_or((s, ""), |p| (&s[..p], &s[p..]));
            let valid = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '-';
            if key.is_empty() || !key.chars().all(valid) {
                return None;
            }
            let mut indices = Vec::new();
            let mut rest = rest;
            while let Some(r) = rest.strip_prefix('[') {
                let end = r.find(']')?;
                indices.push(r[..end].parse().ok()?);
                rest = &r[end + 1..];
            }
            rest.is_empty().then_some(Segment { key, indices })
        })
        .collect()
}

/// Segments written back as a path.
fn render(segs: &[Segment<'_>]) -> String {
    segs.iter()
        .map(|s| {
            let idx: String = s.indices.iter().map(|i| format!("[{i}]")).collect();
            format!("{}{idx}", s.key)
        })
        .collect::<Vec<_>>()
        .join(".")
}

/// True when `path` is a well-formed dotted path with optional `[i]` indices.
pub fn is_well_formed(path: &str) -> bool {
    segments(path).is_some()
}

/// Sets `path` to `value` in `doc`, creating missing tables on the way. A number set on an
/// array of numbers without an index sets every element (`plant.damping = 0.01`). Errors say
/// which part of the path does not exist.
pub fn set(doc: &mut DocumentMut, path: &str, value: &Value) -> Result<(), String> {
    let segs = segments(path).ok_or_else(|| {
        format!("{path:?} is not a field path (dotted keys with optional [index], e.g. plant.payload or controller.kv[1])")
    })?;
    let mut table: &mut Table = doc.as_table_mut();
    let last = segs.len() - 1;
    for (n, seg) in segs.iter().enumerate() {
        let walked = render(&segs[..=n]);
        if n == last && seg.indices.is_empty() {
            return assign(table, seg.key, value);
        }
        if !table.contains_key(seg.key) {
            if !seg.indices.is_empty() {
                return Err(format!("{walked}: the scenario has no {}", seg.key));
            }
            let mut t = Table::new();
            t.set_implicit(true);
            table.insert(seg.key, Item::Table(t));
        }
        let item: &mut Item = table.get_mut(seg.key).expect("inserted above");
        if let Some(&i) = seg.indices.first() {
            if seg.indices.len() > 1 {
                return Err(format!(
                    "{walked}: nested arrays cannot be set by path; set the whole {}",
                    seg.key
                ));
            }
            let len = match &*item {
                Item::ArrayOfTables(a) => a.len(),
                Item::Value(Value::Array(a)) => a.len(),
                _ => return Err(format!("{walked}: {} is not an array", seg.key)),
            };
            if i >= len {
                return Err(format!(
                    "{walked}: the scenario's {} has {len} elements, no index {i}",
                    seg.key
                ));
            }
            return match item {
                Item::Value(Value::Array(a)) if n == last => {
                    a.replace(i, value.clone());
                    Ok(())
                }
                Item::ArrayOfTables(a) if n < last => {
                    descend(a.get_mut(i).expect("index checked"), &segs[n + 1..], value)
                        .map_err(|e| format!("{walked}.{e}"))
                }
                Item::ArrayOfTables(_) => Err(format!("{walked}: is a table, not a value")),
                _ => Err(format!("{walked}: is a value, it has no fields")),
            };
        }
        table = match item {
            Item::Table(t) => t,
            Item::Value(Value::InlineTable(_)) => {
                // Turn `x = { a = 1 }` into a table so its keys can be set the same way.
                let inline = std::mem::take(item)
                    .into_value()
                    .ok()
                    .and_then(|v| v.as_inline_table().cloned())
                    .expect("an inline table");
                *item = Item::Table(inline.into_table());
                item.as_table_mut().expect("converted above")
            }
            _ => return Err(format!("{walked}: is a value, it has no fields")),
        };
    }
    unreachable!("the last segment returns")
}

/// Continues [`set`] inside an element of an array of tables.
fn descend(table: &mut Table, rest: &[Segment<'_>], value: &Value) -> Result<(), String> {
    let path = render(rest);
    let mut doc = DocumentMut::new();
    *doc.as_table_mut() = std::mem::take(table);
    let r = set(&mut doc, &path, value);
    *table = std::mem::take(doc.as_table_mut());
    r
}

/// Sets `key` of `table`: every element of an array of numbers for a number, else the value.
fn assign(table: &mut Table, key: &str, value: &Value) -> Result<(), String> {
    let is_number = |v: &Value| matches!(v, Value::Float(_) | Value::Integer(_));
    match table.get_mut(key) {
        Some(Item::Value(Value::Array(a)))
            if is_number(value) && !a.is_empty() && a.iter().all(is_number) =>
        {
            for i in 0..a.len() {
                a.replace(i, value.clone());
            }
        }
        Some(Item::Table(_)) | Some(Item::ArrayOfTables(_)) => {
            return Err(format!("{key} is a table; a campaign sets values"));
        }
        _ => {
            table.insert(key, Item::Value(value.clone()));
        }
    }
    Ok(())
}

/// The value at `path`, if the document has one there (an integer keeps its type).
pub fn get(doc: &DocumentMut, path: &str) -> Option<Value> {
    let mut item: &Item = doc.as_item();
    for seg in segments(path)? {
        item = item.get(seg.key)?;
        for i in seg.indices {
            item = item.get(i)?;
        }
    }
    item.as_value().cloned()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(text: &str) -> DocumentMut {
        text.parse().expect("valid TOML")
    }

    #[test]
    fn sets_existing_new_indexed_and_nested_fields() {
        let mut d = doc("a = 1\n[plant]\npayload = 6.0\ndamping = [0.1, 0.2]\n[[events]]\nt = 1.0\nmass = 2.0\n");
        set(&mut d, "plant.payload", &Value::from(2.5)).unwrap();
        set(&mut d, "plant.damping", &Value::from(0.01)).unwrap();
        set(&mut d, "sensors.joint_noise", &Value::from(1e-3)).unwrap();
        set(&mut d, "events[0].mass", &Value::from(3.0)).unwrap();
        set(&mut d, "plant.damping[1]", &Value::from(0.5)).unwrap();
        let back: toml::Value = toml::from_str(&d.to_string()).unwrap();
        assert_eq!(back["plant"]["payload"].as_float(), Some(2.5));
        let damping: Vec<f64> = back["plant"]["damping"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_float().unwrap())
            .collect();
        assert_eq!(damping, [0.01, 0.5]);
        assert_eq!(back["sensors"]["joint_noise"].as_float(), Some(1e-3));
        assert_eq!(back["events"][0]["mass"].as_float(), Some(3.0));
        assert_eq!(
            get(&d, "events[0].mass").and_then(|v| v.as_float()),
            Some(3.0)
        );
        assert_eq!(
            get(&d, "plant.damping[1]").and_then(|v| v.as_float()),
            Some(0.5)
        );
        assert_eq!(get(&d, "a").and_then(|v| v.as_integer()), Some(1));
    }

    #[test]
    fn refuses_what_does_not_exist_or_is_malformed() {
        let mut d = doc("[plant]\npayload = 6.0\ndamping = [0.1]\n");
        let v = Value::from(1.0);
        assert!(set(&mut d, "plant.damping[3]", &v)
            .unwrap_err()
            .contains("no index 3"));
        assert!(set(&mut d, "events[0].mass", &v)
            .unwrap_err()
            .contains("no events"));
        assert!(set(&mut d, "plant", &v).unwrap_err().contains("is a table"));
        assert!(set(&mut d, "plant.payload.x", &v)
            .unwrap_err()
            .contains("is a value"));
        for bad in ["", "a..b", "a[x]", "a[1", "a b"] {
            assert!(!is_well_formed(bad), "{bad}");
            assert!(set(&mut d, bad, &v).is_err(), "{bad}");
        }
    }

    #[test]
    fn inline_tables_are_reached_too() {
        let mut d = doc("[controller]\nstartup = { kind = \"blend\", duration = 1.5 }\n");
        set(&mut d, "controller.startup.duration", &Value::from(0.5)).unwrap();
        let back: toml::Value = toml::from_str(&d.to_string()).unwrap();
        assert_eq!(
            back["controller"]["startup"]["duration"].as_float(),
            Some(0.5)
        );
        assert_eq!(
            back["controller"]["startup"]["kind"].as_str(),
            Some("blend")
        );
    }
}
