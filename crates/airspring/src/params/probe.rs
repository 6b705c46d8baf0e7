//! The fields the serde derive of [`Parameters`] declares, read off its
//! `deserialize_struct` calls: what the registry's test checks its table against.

use std::fmt;

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, Visitor};

use super::Parameters;

/// The sections and their fields, as the serde derive of [`Parameters`] declares them.
pub(crate) fn probed_sections() -> Vec<(&'static str, Vec<&'static str>)> {
    let mut probe = FieldProbe::default();
    // The probe visits every section with an empty table; the parameters it
    // builds are the defaults, and only the field lists are kept. A section
    // that an empty table does not make (one without defaults) stops a pass
    // after its fields are read; the next pass leaves it out (the parameter
    // set's own default fills it) and goes on with the others.
    loop {
        let failed = probe.failed.len();
        let done = <Parameters as serde::Deserialize>::deserialize(&mut probe).is_ok();
        if done || probe.failed.len() == failed {
            break;
        }
    }
    probe.sections
}

/// A deserializer that records the field lists the serde derive passes to
/// `deserialize_struct`: the top level's are the sections, each section's its
/// keys. Every section is visited with an empty table, so it takes its defaults.
#[derive(Default)]
struct FieldProbe {
    sections: Vec<(&'static str, Vec<&'static str>)>,
    /// The section being visited.
    current: Option<&'static str>,
    /// Sections read whose empty table made no value: left out of later passes.
    failed: Vec<&'static str>,
}

#[derive(Debug)]
struct ProbeError(String);

impl fmt::Display for ProbeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProbeError {}

impl de::Error for ProbeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        ProbeError(msg.to_string())
    }
}

impl<'de> Deserializer<'de> for &mut FieldProbe {
    type Error = ProbeError;

    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, ProbeError> {
        Err(de::Error::custom("the parameter set is a table of tables"))
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, ProbeError> {
        match self.current {
            None => {
                if self.sections.is_empty() {
                    self.sections = fields.iter().map(|f| (*f, Vec::new())).collect();
                }
                visitor.visit_map(Sections {
                    probe: self,
                    fields,
                    next: 0,
                })
            }
            Some(section) => {
                if let Some((_, f)) = self.sections.iter_mut().find(|(s, _)| *s == section) {
                    *f = fields.to_vec();
                }
                visitor.visit_map(Empty)
            }
        }
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map enum identifier ignored_any
    }
}

/// The top level as a map of every section to an empty table.
struct Sections<'a> {
    probe: &'a mut FieldProbe,
    fields: &'static [&'static str],
    next: usize,
}

impl<'de> MapAccess<'de> for Sections<'_> {
    type Error = ProbeError;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, ProbeError> {
        while self
            .fields
            .get(self.next)
            .is_some_and(|f| self.probe.failed.contains(f))
        {
            self.next += 1;
        }
        match self.fields.get(self.next) {
            Some(f) => seed
                .deserialize(de::value::BorrowedStrDeserializer::new(f))
                .map(Some),
            None => Ok(None),
        }
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, ProbeError> {
        let section = self.fields[self.next];
        self.next += 1;
        self.probe.current = Some(section);
        let v = seed.deserialize(&mut *self.probe);
        self.probe.current = None;
        if v.is_err() {
            self.probe.failed.push(section);
        }
        v
    }
}

/// An empty table: a section with every field at its default.
struct Empty;

impl<'de> MapAccess<'de> for Empty {
    type Error = ProbeError;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        _: K,
    ) -> Result<Option<K::Value>, ProbeError> {
        Ok(None)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, _: V) -> Result<V::Value, ProbeError> {
        Err(de::Error::custom("an empty table has no values"))
    }
}
