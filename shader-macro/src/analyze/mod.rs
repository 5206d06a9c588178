//! The analyses, one per file: [`check`] (names and types), [`uniformity`],
//! [`derivatives`] (the derivative cone), [`needs`] and [`unit`] (vectors of length at
//! most 1); [`builtins`] is the catalogue they share.

pub mod builtins;
pub mod check;
pub mod derivatives;
pub mod needs;
pub mod uniformity;
pub mod unit;

use std::collections::HashMap;

use crate::ast::{Input, Item, Shader};
use crate::report::Errors;

/// One surface with every analysis done: what the lowering and the expander read.
pub struct Analyzed {
    /// The typed surface.
    pub shader: Shader,
    /// Uniform/varying facts.
    pub uni: uniformity::Uniformity,
    /// The derivative cone.
    pub cone: derivatives::Cone,
    /// The globals read / needed with derivatives.
    pub needs: needs::NeedSets,
    /// The vectors known to have length at most 1.
    pub unit: unit::UnitVars,
}

/// The outcome for one surface: analyzed, or failed (its errors are in the collector).
pub enum Outcome {
    /// Ready to expand.
    Ok(Box<Analyzed>),
    /// Checking failed; the expander emits a stub so that later uses do not cascade.
    Failed(Box<Shader>),
}

/// Check and analyze every surface. Errors are batched per stage and per surface: a
/// surface whose check fails is not analyzed further.
pub fn analyze(input: &Input, errors: &mut Errors) -> Vec<Outcome> {
    let helpers: HashMap<String, &crate::ast::HelperDef> = input
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Helper(h) => Some((h.name.to_string(), h)),
            Item::Surface(_) => None,
        })
        .collect();
    let mut out = Vec::new();
    for item in &input.items {
        let Item::Surface(def) = item else { continue };
        let mut local = Errors::new();
        let shader = check::check_surface(def, &helpers, &mut local);
        if !local.is_empty() {
            errors.extend(local);
            out.push(Outcome::Failed(Box::new(shader)));
            continue;
        }
        let uni = uniformity::analyze(&shader, &mut local);
        let cone = derivatives::analyze(&shader, &uni, &mut local);
        let needs = needs::analyze(&shader, &cone);
        let unit = unit::analyze(&shader);
        if !local.is_empty() {
            errors.extend(local);
            out.push(Outcome::Failed(Box::new(shader)));
            continue;
        }
        out.push(Outcome::Ok(Box::new(Analyzed {
            shader,
            uni,
            cone,
            needs,
            unit,
        })));
    }
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use proc_macro2::TokenStream;

    /// Parse and check one surface (panics on errors: for tests).
    pub fn checked(src: TokenStream) -> (Shader, uniformity::Uniformity, Errors) {
        let mut errors = Errors::new();
        let input = crate::parse::parse(src, &mut errors).expect("parses");
        let mut outs = analyze(&input, &mut errors);
        assert!(
            errors.is_empty(),
            "{:?}",
            errors.finish().unwrap_err().to_compile_error().to_string()
        );
        match outs.remove(0) {
            Outcome::Ok(a) => (a.shader, a.uni, Errors::new()),
            Outcome::Failed(_) => unreachable!("no errors were reported"),
        }
    }

    /// Parse and fully analyze one surface.
    pub fn analyzed(src: TokenStream) -> Analyzed {
        let mut errors = Errors::new();
        let input = crate::parse::parse(src, &mut errors).expect("parses");
        let mut outs = analyze(&input, &mut errors);
        assert!(
            errors.is_empty(),
            "{}",
            errors.finish().unwrap_err().to_compile_error()
        );
        match outs.remove(0) {
            Outcome::Ok(a) => *a,
            Outcome::Failed(_) => unreachable!("no errors were reported"),
        }
    }

    /// The error messages of a source.
    pub fn errors_of(src: TokenStream) -> Vec<String> {
        let mut errors = Errors::new();
        match crate::parse::parse(src, &mut errors) {
            Ok(input) => {
                let _ = analyze(&input, &mut errors);
            }
            Err(e) => errors.push(e),
        }
        match errors.finish() {
            Ok(()) => Vec::new(),
            Err(e) => e.into_iter().map(|e| e.to_string()).collect(),
        }
    }
}
