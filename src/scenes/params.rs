//! Parameter specs and values: the one place where a raw string from a URL,
//! a `--set` flag or a text box becomes a parameter value. Out-of-range
//! numbers are clamped with a note; anything that cannot be parsed is an
//! error naming the parameter and what it accepts. The browser and the CLI
//! differ only in what they do with an error (ignore it with a notice, or
//! exit 2).

use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;

/// How a numeric slider maps to its value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Scale {
    Linear,
    Log,
}

/// What values a parameter accepts.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// A number in [min, max]; `integer` rounds it.
    Range {
        min: f64,
        max: f64,
        scale: Scale,
        integer: bool,
    },
    /// One name among `options` (name, label).
    Choice {
        options: &'static [(&'static str, &'static str)],
    },
    /// Any subset of `options`, written comma-separated.
    Set {
        options: &'static [(&'static str, &'static str)],
    },
}

/// The declaration of one scene parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamSpec {
    pub name: &'static str,
    pub label: &'static str,
    pub unit: &'static str,
    /// The default, written as it would be in a URL.
    pub default: &'static str,
    pub help: &'static str,
    pub kind: Kind,
    /// A view or analysis setting (a fit window, a camera angle): the
    /// running scene takes it without starting over.
    pub live: bool,
}

/// A parameter value.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    Number(f64),
    Choice(String),
    Set(Vec<String>),
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Number(x) => write!(f, "{}", format_number(*x)),
            Value::Choice(s) => f.write_str(s),
            Value::Set(v) => f.write_str(&v.join(",")),
        }
    }
}

/// Shortest text that parses back to the same f64 (Rust's `{}` and `{:e}`
/// are round-trip exact), with an exponent for very small or large values
/// so 1e-10 reads as 1e-10 and not as 0.0000000001.
pub fn format_number(x: f64) -> String {
    if x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e9) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Why a raw value was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub name: String,
    pub message: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// Const builders, so a scene's parameter table reads as a table:
/// `ParamSpec::number("dt", "time step", "0.5", 1e-3, 10.0).log().unit("time").help("...")`.
impl ParamSpec {
    const fn base(
        name: &'static str,
        label: &'static str,
        default: &'static str,
        kind: Kind,
    ) -> Self {
        ParamSpec {
            name,
            label,
            unit: "",
            default,
            help: "",
            kind,
            live: false,
        }
    }

    pub const fn number(
        name: &'static str,
        label: &'static str,
        default: &'static str,
        min: f64,
        max: f64,
    ) -> Self {
        Self::base(
            name,
            label,
            default,
            Kind::Range {
                min,
                max,
                scale: Scale::Linear,
                integer: false,
            },
        )
    }

    /// A number rounded to an integer.
    pub const fn integer(
        name: &'static str,
        label: &'static str,
        default: &'static str,
        min: f64,
        max: f64,
    ) -> Self {
        let mut spec = Self::number(name, label, default, min, max);
        if let Kind::Range {
            ref mut integer, ..
        } = spec.kind
        {
            *integer = true;
        }
        spec
    }

    pub const fn choice(
        name: &'static str,
        label: &'static str,
        default: &'static str,
        options: &'static [(&'static str, &'static str)],
    ) -> Self {
        Self::base(name, label, default, Kind::Choice { options })
    }

    pub const fn set(
        name: &'static str,
        label: &'static str,
        default: &'static str,
        options: &'static [(&'static str, &'static str)],
    ) -> Self {
        Self::base(name, label, default, Kind::Set { options })
    }

    /// A logarithmic slider (numbers only).
    pub const fn log(mut self) -> Self {
        if let Kind::Range { ref mut scale, .. } = self.kind {
            *scale = Scale::Log;
        }
        self
    }

    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = unit;
        self
    }

    pub const fn help(mut self, help: &'static str) -> Self {
        self.help = help;
        self
    }

    /// Marks a parameter the running scene takes without a rebuild.
    pub const fn live(mut self) -> Self {
        self.live = true;
        self
    }

    /// What the parameter accepts, in words, for messages.
    pub fn accepted(&self) -> String {
        match &self.kind {
            Kind::Range {
                min, max, integer, ..
            } => {
                let what = if *integer { "an integer" } else { "a number" };
                format!(
                    "{what} in [{}, {}]",
                    format_number(*min),
                    format_number(*max)
                )
            }
            Kind::Choice { options } => format!("one of {}", names(options)),
            Kind::Set { options } => format!("a comma-separated subset of {}", names(options)),
        }
    }

    /// Parses a raw value. `Ok((value, Some(note)))` when it was clamped.
    pub fn parse(&self, raw: &str) -> Result<(Value, Option<String>), ParamError> {
        let raw = raw.trim();
        let refuse = |why: String| ParamError {
            name: self.name.to_string(),
            message: format!("{}: {why}; expected {}", self.name, self.accepted()),
        };
        match &self.kind {
            Kind::Range {
                min, max, integer, ..
            } => {
                let x: f64 = raw
                    .parse()
                    .map_err(|_| refuse(format!("'{raw}' is not a number")))?;
                if !x.is_finite() {
                    return Err(refuse(format!("'{raw}' is not a finite number")));
                }
                let rounded = if *integer { x.round() } else { x };
                let clamped = rounded.clamp(*min, *max);
                let note = (clamped != x).then(|| {
                    let (lo, hi) = (format_number(*min), format_number(*max));
                    format!(
                        "{} = {raw} is outside [{lo}, {hi}]; set to {}",
                        self.name,
                        format_number(clamped)
                    )
                });
                Ok((Value::Number(clamped), note))
            }
            Kind::Choice { options } => {
                if options.iter().any(|(n, _)| *n == raw) {
                    Ok((Value::Choice(raw.to_string()), None))
                } else {
                    Err(refuse(format!("'{raw}' is not an option")))
                }
            }
            Kind::Set { options } => {
                let mut chosen = Vec::new();
                for part in raw.split(',').map(str::trim).filter(|p| !p.is_empty()) {
                    if !options.iter().any(|(n, _)| *n == part) {
                        return Err(refuse(format!("'{part}' is not an option")));
                    }
                    if !chosen.iter().any(|c| c == part) {
                        chosen.push(part.to_string());
                    }
                }
                // Keep the declaration order, so equal sets print equally.
                chosen.sort_by_key(|c| options.iter().position(|(n, _)| n == c));
                Ok((Value::Set(chosen), None))
            }
        }
    }

    pub fn default_value(&self) -> Value {
        self.parse(self.default)
            .unwrap_or_else(|e| panic!("default of {} does not parse: {e}", self.name))
            .0
    }
}

fn names(options: &[(&str, &str)]) -> String {
    options
        .iter()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A full set of values for a scene's parameters, in declaration order.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    specs: &'static [ParamSpec],
    values: Vec<Value>,
}

/// The outcome of reading raw name=value pairs against the specs.
#[derive(Clone, Debug, Default)]
pub struct Parsed {
    /// Values that were clamped, in words.
    pub notes: Vec<String>,
    /// Unknown names and values that did not parse; those were left as they were.
    pub errors: Vec<ParamError>,
}

impl Params {
    pub fn defaults(specs: &'static [ParamSpec]) -> Self {
        Params {
            specs,
            values: specs.iter().map(ParamSpec::default_value).collect(),
        }
    }

    pub fn specs(&self) -> &'static [ParamSpec] {
        self.specs
    }

    fn index(&self, name: &str) -> Option<usize> {
        self.specs.iter().position(|s| s.name == name)
    }

    pub fn get(&self, name: &str) -> Option<&Value> {
        self.index(name).map(|i| &self.values[i])
    }

    /// A numeric parameter. Panics on a name the scene did not declare: that
    /// is a bug in the scene, not bad input.
    pub fn number(&self, name: &str) -> f64 {
        match self.get(name) {
            Some(Value::Number(x)) => *x,
            other => panic!("parameter {name} is not a declared number: {other:?}"),
        }
    }

    pub fn choice(&self, name: &str) -> &str {
        match self.get(name) {
            Some(Value::Choice(s)) => s,
            other => panic!("parameter {name} is not a declared choice: {other:?}"),
        }
    }

    pub fn set(&self, name: &str) -> &[String] {
        match self.get(name) {
            Some(Value::Set(v)) => v,
            other => panic!("parameter {name} is not a declared set: {other:?}"),
        }
    }

    /// Sets a number the scene corrected (beyond what its range clamps: a
    /// cutoff the box cannot hold). Panics on an undeclared name.
    pub fn correct(&mut self, name: &str, x: f64) {
        match self.index(name).map(|i| &mut self.values[i]) {
            Some(Value::Number(v)) => *v = x,
            other => panic!("parameter {name} is not a declared number: {other:?}"),
        }
    }

    /// Sets one parameter from raw text: `Ok(Some(note))` if it was clamped.
    pub fn set_raw(&mut self, name: &str, raw: &str) -> Result<Option<String>, ParamError> {
        let Some(i) = self.index(name) else {
            let known: Vec<&str> = self.specs.iter().map(|s| s.name).collect();
            return Err(ParamError {
                name: name.to_string(),
                message: format!("unknown parameter '{name}'; known: {}", known.join(", ")),
            });
        };
        let (value, note) = self.specs[i].parse(raw)?;
        self.values[i] = value;
        Ok(note)
    }

    /// Applies raw pairs in order; bad ones are reported and skipped.
    pub fn apply<'a>(&mut self, pairs: impl IntoIterator<Item = (&'a str, &'a str)>) -> Parsed {
        let mut parsed = Parsed::default();
        for (name, raw) in pairs {
            match self.set_raw(name, raw) {
                Ok(Some(note)) => parsed.notes.push(note),
                Ok(None) => {}
                Err(e) => parsed.errors.push(e),
            }
        }
        parsed
    }

    /// (name, value) in declaration order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &Value)> {
        self.specs.iter().map(|s| s.name).zip(&self.values)
    }

    /// The values as a JSON-ready map.
    pub fn to_map(&self) -> BTreeMap<&'static str, Value> {
        self.iter().map(|(n, v)| (n, v.clone())).collect()
    }

    /// The pairs that differ from the defaults, as raw text (for URLs).
    pub fn changed_pairs(&self) -> Vec<(&'static str, String)> {
        self.specs
            .iter()
            .zip(&self.values)
            .filter(|(s, v)| s.default_value() != **v)
            .map(|(s, v)| (s.name, v.to_string()))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    static SPECS: [ParamSpec; 3] = [
        ParamSpec::number("dt", "time step", "0.1", 1e-3, 10.0).log(),
        ParamSpec::choice("mode", "mode", "a", &[("a", "A"), ("b", "B")]),
        ParamSpec::set("pick", "pick", "x", &[("x", "X"), ("y", "Y"), ("z", "Z")]),
    ];

    #[test]
    fn out_of_range_is_clamped_with_a_note_naming_the_range() {
        let mut p = Params::defaults(&SPECS);
        let note = p.set_raw("dt", "1e9").unwrap().expect("a clamp note");
        assert_eq!(p.number("dt"), 10.0);
        assert!(
            note.contains("dt") && note.contains("[0.001, 10]"),
            "{note}"
        );
    }

    #[test]
    fn unparsable_and_unknown_are_errors_and_change_nothing() {
        let mut p = Params::defaults(&SPECS);
        let parsed = p.apply([("dt", "abc"), ("nope", "1"), ("mode", "c"), ("dt", "inf")]);
        assert_eq!(parsed.errors.len(), 4);
        assert!(parsed.errors[0].message.contains("'abc' is not a number"));
        assert!(parsed.errors[1]
            .message
            .contains("unknown parameter 'nope'"));
        assert!(parsed.errors[2].message.contains("one of a, b"));
        assert_eq!(p, Params::defaults(&SPECS));
    }

    #[test]
    fn sets_keep_declaration_order_and_round_trip() {
        let mut p = Params::defaults(&SPECS);
        p.set_raw("pick", "z, x,z").unwrap();
        assert_eq!(p.set("pick"), ["x", "z"]);
        assert_eq!(p.changed_pairs(), vec![("pick", "x,z".to_string())]);
        assert!(p.set_raw("pick", "x,w").is_err());
    }
}
