//! Parsing the items of a `shader!` block.
//!
//! Headers are parsed by hand (`surface` is not a Rust keyword); bodies are parsed as
//! `syn` statements, so the checker sees Rust syntax trees with the user's spans.
//! Problems that do not stop parsing (a parameter without a default, an unsupported
//! parameter type, a duplicate name) are collected so that the rest still checks.

use proc_macro2::{Ident, Span, TokenStream, TokenTree};
use syn::parse::{ParseStream, Parser};
use syn::{braced, parenthesized, Token};

use crate::ast::{DerivKind, HelperDef, Input, Item, ParamDef, SurfaceDef, Ty};
use crate::report::{Errors, Problem};

/// Parse the macro input; syntax errors are fatal, the rest go to `errors`.
pub fn parse(tokens: TokenStream, errors: &mut Errors) -> syn::Result<Input> {
    let mut local = Errors::new();
    let parser = |input: ParseStream| -> syn::Result<Input> {
        let mut items = Vec::new();
        while !input.is_empty() {
            items.push(parse_item(input, &mut local)?);
        }
        Ok(Input { items })
    };
    let out = parser.parse2(tokens);
    errors.extend(local);
    out
}

fn parse_item(input: ParseStream, errors: &mut Errors) -> syn::Result<Item> {
    let attrs = input.call(syn::Attribute::parse_outer)?;
    let vis: syn::Visibility = input.parse()?;
    if input.peek(Token![fn]) {
        let f: syn::ItemFn = input.parse()?;
        return Ok(Item::Helper(helper(f, errors)));
    }
    let kw: Ident = match input.parse::<Ident>() {
        Ok(k) if k == "surface" => k,
        Ok(k) => return Err(Problem::BadItem.at(k.span())),
        Err(e) => return Err(Problem::BadItem.at(e.span())),
    };
    let _ = kw;
    let name: Ident = input.parse()?;
    let content;
    parenthesized!(content in input);
    let mut params: Vec<ParamDef> = Vec::new();
    while !content.is_empty() {
        let pname: Ident = content.parse()?;
        content.parse::<Token![:]>()?;
        let ty: syn::Type = content.parse()?;
        let ty_span = crate::ast::Range::of(&ty);
        let pty = param_type(&ty).unwrap_or_else(|| {
            errors.report(ty_span, Problem::BadParamType(type_text(&ty)));
            Ty::Float
        });
        let default = if content.peek(Token![=]) {
            content.parse::<Token![=]>()?;
            Some(content.parse::<syn::Expr>()?)
        } else {
            errors.report(pname.span(), Problem::MissingDefault(pname.to_string()));
            None
        };
        if params.iter().any(|p| p.name == pname) {
            errors.report(pname.span(), Problem::DuplicateParam(pname.to_string()));
        } else {
            params.push(ParamDef {
                name: pname,
                ty: pty,
                ty_span: ty_span.start,
                default: default.unwrap_or_else(|| match pty {
                    Ty::Bool => syn::parse_quote!(false),
                    Ty::Int => syn::parse_quote!(0),
                    _ => syn::parse_quote!(0.0),
                }),
            });
        }
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    let body_tokens;
    braced!(body_tokens in input);
    let raw: TokenStream = body_tokens.fork().parse()?;
    if let Some((span, problem)) = unreadable(&raw) {
        errors.report(span, problem);
        let _: TokenStream = body_tokens.parse()?;
        // Parse nothing of a body we cannot read; the stub still gets emitted.
        return Ok(Item::Surface(SurfaceDef {
            docs: docs(&attrs),
            vis,
            name,
            params,
            body: syn::parse_quote!({}),
            deriv: DerivKind::Deriv,
        }));
    }
    // Parsed in place, not from `raw`: an incomplete last statement is then reported
    // at the closing brace instead of at the call site.
    let stmts = body_tokens.call(syn::Block::parse_within)?;
    let mut deriv = DerivKind::Deriv;
    for a in &attrs {
        if a.path().is_ident("doc") {
            continue;
        }
        if a.path().is_ident("derivatives") {
            match a.parse_args::<Ident>() {
                Ok(k) if k == "grad" => deriv = DerivKind::Grad,
                Ok(k) if k == "deriv" => deriv = DerivKind::Deriv,
                _ => errors.report(crate::ast::Range::of(&a), Problem::BadAttribute),
            }
        } else {
            errors.report(crate::ast::Range::of(&a), Problem::BadAttribute);
        }
    }
    Ok(Item::Surface(SurfaceDef {
        docs: docs(&attrs),
        vis,
        name,
        params,
        body: syn::Block {
            brace_token: Default::default(),
            stmts,
        },
        deriv,
    }))
}

fn docs(attrs: &[syn::Attribute]) -> Vec<syn::Attribute> {
    attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .cloned()
        .collect()
}

fn helper(f: syn::ItemFn, errors: &mut Errors) -> HelperDef {
    let mut params = Vec::new();
    for arg in &f.sig.inputs {
        match arg {
            syn::FnArg::Typed(pt) => {
                let name = match &*pt.pat {
                    syn::Pat::Ident(pi) => pi.ident.clone(),
                    other => {
                        errors.report(
                            crate::ast::Range::of(&other),
                            Problem::Unsupported {
                                what: "a pattern",
                                instead: "name the parameter: `x: f32`",
                            },
                        );
                        continue;
                    }
                };
                let ty = param_type(&pt.ty).unwrap_or_else(|| {
                    errors.report(
                        crate::ast::Range::of(&pt.ty),
                        Problem::BadParamType(type_text(&pt.ty)),
                    );
                    Ty::Float
                });
                params.push((name, ty));
            }
            syn::FnArg::Receiver(r) => errors.report(
                crate::ast::Range::of(&r),
                Problem::Unsupported {
                    what: "`self`",
                    instead: "helpers are plain functions of their arguments",
                },
            ),
        }
    }
    let ret = match &f.sig.output {
        syn::ReturnType::Default => Ty::Void,
        syn::ReturnType::Type(_, t) => param_type(t).unwrap_or_else(|| {
            errors.report(
                crate::ast::Range::of(&t),
                Problem::BadParamType(type_text(t)),
            );
            Ty::Float
        }),
    };
    HelperDef {
        name: f.sig.ident,
        params,
        ret,
        body: *f.block,
    }
}

/// The language type named by a Rust type (`f32`, `Color`, ...).
pub fn param_type(ty: &syn::Type) -> Option<Ty> {
    let syn::Type::Path(p) = ty else { return None };
    let id = p.path.get_ident()?.to_string();
    Some(match id.as_str() {
        "f32" | "float" => Ty::Float,
        "i32" => Ty::Int,
        "bool" => Ty::Bool,
        "Color" => Ty::Color,
        "Point" | "Vector" | "Normal" => Ty::Vec3,
        _ => return None,
    })
}

fn type_text(ty: &syn::Type) -> String {
    quote::quote!(#ty).to_string().replace(' ', "")
}

/// Constructs that would make the body unparsable as Rust, found before parsing so
/// that they get their own message: a nested `surface name`, RenderMan's `mod(a, b)`.
fn unreadable(tokens: &TokenStream) -> Option<(Span, Problem)> {
    let toks: Vec<TokenTree> = tokens.clone().into_iter().collect();
    for (i, t) in toks.iter().enumerate() {
        match t {
            TokenTree::Ident(id) if id == "surface" => {
                if let Some(TokenTree::Ident(_)) = toks.get(i + 1) {
                    return Some((id.span(), Problem::NestedSurface));
                }
            }
            TokenTree::Ident(id) if id == "mod" => {
                if let Some(TokenTree::Group(_)) = toks.get(i + 1) {
                    let p = Problem::Unsupported {
                        what: "`mod`",
                        instead: "RenderMan's `mod(a, b)` is written `modulo(a, b)` (`mod` is a Rust keyword)",
                    };
                    return Some((id.span(), p));
                }
            }
            TokenTree::Group(g) => {
                if let Some(found) = unreadable(&g.stream()) {
                    return Some(found);
                }
            }
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn parses_the_screen_header() {
        let mut errors = Errors::new();
        let input = parse(
            quote! {
                /// Docs.
                pub surface screen(Ka: f32 = 1.0, specularcolor: Color = color(1.0, 1.0, 1.0)) {
                    Ci = Cs;
                }
                fn twice(x: f32) -> f32 { x * 2.0 }
            },
            &mut errors,
        )
        .unwrap();
        assert!(errors.is_empty());
        assert_eq!(input.items.len(), 2);
        let Item::Surface(s) = &input.items[0] else {
            panic!()
        };
        assert_eq!(s.name, "screen");
        assert_eq!(s.params.len(), 2);
        assert_eq!(s.params[1].ty, Ty::Color);
        assert_eq!(s.docs.len(), 1);
        let Item::Helper(h) = &input.items[1] else {
            panic!()
        };
        assert_eq!(h.ret, Ty::Float);
    }

    #[test]
    fn header_problems_are_collected() {
        let mut errors = Errors::new();
        let input = parse(
            quote! { surface a(x: f32, y: String = 1.0, x: f32 = 2.0) { } },
            &mut errors,
        )
        .unwrap();
        assert_eq!(input.items.len(), 1);
        let msgs: Vec<String> = errors
            .finish()
            .unwrap_err()
            .into_iter()
            .map(|e| e.to_string())
            .collect();
        assert_eq!(msgs.len(), 3, "{msgs:?}");
        assert!(msgs[0].contains("no default"));
        assert!(msgs[1].contains("not a shader parameter type"));
        assert!(msgs[2].contains("declared twice"));
    }

    #[test]
    fn nested_surface_is_found() {
        let mut errors = Errors::new();
        parse(quote! { surface a() { surface b() { } } }, &mut errors).unwrap();
        assert!(errors
            .finish()
            .unwrap_err()
            .to_string()
            .contains("inside another surface"));
    }
}
