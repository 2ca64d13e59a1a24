//! Finding variables: by model, by name, by value reference (a direct index), and the inputs an
//! output depends on directly.

use super::table::VARIABLES;
use super::types::{Feedthrough, ModelKind, Variable};

/// The variables of one model, in table order.
pub fn model_variables(kind: ModelKind) -> impl Iterator<Item = &'static Variable> {
    VARIABLES.iter().filter(move |v| v.models.contains(kind))
}

/// The variable of that FMI name in the model, if it has one.
pub fn by_name(kind: ModelKind, name: &str) -> Option<&'static Variable> {
    model_variables(kind).find(|v| v.name == name)
}

/// Value references are below this (checked by a test): the index is a fixed array.
const VR_SLOTS: usize = 512;

/// Lookup by value reference: a direct index (hosts call this for every value of every
/// fmi2Get/Set, so it must not scan the table). The index lives inline in the static, not on
/// the heap: a host that dlcloses the library must not find memory that only a vanished static
/// pointed to.
pub fn by_value_reference(kind: ModelKind, vr: u32) -> Option<&'static Variable> {
    static INDEX: std::sync::LazyLock<[[Option<u16>; VR_SLOTS]; 2]> =
        std::sync::LazyLock::new(|| {
            ModelKind::ALL.map(|k| {
                let mut index = [None; VR_SLOTS];
                for (i, v) in VARIABLES.iter().enumerate() {
                    if v.models.contains(k)
                        && let Some(slot) = index.get_mut(v.value_reference as usize)
                    {
                        *slot = Some(i as u16);
                    }
                }
                index
            })
        });
    let slot = INDEX[kind as usize].get(vr as usize).copied().flatten()?;
    Some(&VARIABLES[slot as usize])
}

/// The input names an output depends on directly in the given model.
pub fn direct_dependencies(kind: ModelKind, var: &Variable) -> &'static [&'static str] {
    feedthrough_inputs(kind, var.feedthrough)
}

pub(super) fn feedthrough_inputs(
    kind: ModelKind,
    feedthrough: Feedthrough,
) -> &'static [&'static str] {
    match (feedthrough, kind) {
        (Feedthrough::ShaftSpeed, _) => &["shaft.speed"],
        (Feedthrough::JournalPosition, ModelKind::BearingElement) => &["journal.x", "journal.y"],
        _ => &[],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn value_references_and_names_are_unique_in_each_model() {
        for kind in ModelKind::ALL {
            let mut vrs = HashSet::new();
            let mut names = HashSet::new();
            for v in model_variables(kind) {
                assert!(
                    vrs.insert(v.value_reference),
                    "duplicate vr {} in {kind:?}",
                    v.value_reference
                );
                assert!(
                    names.insert(v.name),
                    "duplicate name {} in {kind:?}",
                    v.name
                );
            }
        }
    }
    #[test]
    fn every_value_reference_fits_the_index() {
        assert!(
            VARIABLES
                .iter()
                .all(|v| (v.value_reference as usize) < VR_SLOTS)
        );
    }
    #[test]
    fn value_reference_index_agrees_with_the_table() {
        for kind in ModelKind::ALL {
            for vr in 0..VR_SLOTS as u32 + 10 {
                let scan = model_variables(kind)
                    .find(|v| v.value_reference == vr)
                    .map(|v| v.name);
                assert_eq!(
                    by_value_reference(kind, vr).map(|v| v.name),
                    scan,
                    "{kind:?} vr {vr}"
                );
            }
        }
    }
}
