//! The stdlib shaders as they are, cut at every token, and with every token
//! deleted, every group unwrapped and every pair of siblings swapped.

use proc_macro2::TokenTree;

use super::harness::{edited, size, stdlib_shaders, truncate, Tally};

#[test]
fn robustness_the_stdlib_shaders_expand_cleanly() {
    let shaders = stdlib_shaders();
    assert!(
        shaders.len() >= 12,
        "found {} stdlib shaders",
        shaders.len()
    );
    let mut t = Tally::default();
    for (name, ts) in &shaders {
        t.run(name, ts.clone());
    }
    assert_eq!(
        t.rejected, 0,
        "a stdlib shader is rejected: {:?}",
        t.problems
    );
    t.finish("stdlib");
}

#[test]
fn robustness_truncations_of_every_stdlib_shader() {
    let mut t = Tally::default();
    for (name, ts) in stdlib_shaders() {
        let n = size(&ts);
        for k in 0..n {
            t.run(
                &format!("{name} cut after {k} of {n} tokens"),
                truncate(&ts, &mut { k }),
            );
        }
    }
    // Every cut inside the surface header, at least, must be an error.
    assert!(t.rejected > 12 * 10, "{t:?}");
    t.finish("truncations");
}

#[test]
fn robustness_deletions_unwraps_and_swaps_of_every_stdlib_shader() {
    let mut t = Tally::default();
    for (name, ts) in stdlib_shaders() {
        let n = size(&ts);
        for k in 0..n {
            let del = edited(&ts, k, |v, i| {
                v.remove(i);
                true
            });
            if let Some(x) = del {
                t.run(&format!("{name} without token {k}"), x);
            }
            let unwrap = edited(&ts, k, |v, i| match v[i].clone() {
                TokenTree::Group(g) => {
                    v.splice(i..=i, g.stream());
                    true
                }
                _ => false,
            });
            if let Some(x) = unwrap {
                t.run(&format!("{name} with group {k} unwrapped"), x);
            }
            let swap = edited(&ts, k, |v, i| {
                if i + 1 < v.len() {
                    v.swap(i, i + 1);
                    true
                } else {
                    false
                }
            });
            if let Some(x) = swap {
                t.run(&format!("{name} with tokens {k} and the next swapped"), x);
            }
        }
    }
    t.finish("deletions, unwraps, swaps");
}
