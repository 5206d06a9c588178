//! Containment of Grad values and partials over Interval and Affine regions:
//! the partials of a range Grad must enclose the f64 partials at every
//! sampled point.

use super::Grad;
use crate::point::range_case;
use crate::Scalar;

/// Value and both partials.
fn out<S: Scalar>(g: &Grad<S>) -> Vec<S> {
    vec![g.f.clone(), g.du.clone(), g.dv.clone()]
}

#[test]
fn grad_range_smooth() {
    range_case!("grad smooth", [(0.3, 0.34), (1.2, 1.25)], |x| {
        let (u, v) = (
            Grad::variable_u(x[0].clone()),
            Grad::variable_v(x[1].clone()),
        );
        let w = u.clone() * v.clone();
        let chain = (u.sqr() * v.clone()).sin() * (-u.clone()).exp() / v.sqr().add_f32(1.0)
            + u.sqrt() * v.ln();
        [
            w.sqr(),
            w.recip(),
            w.sqrt(),
            w.inversesqrt(),
            w.exp(),
            w.ln(),
            w.log(10.0),
            w.powf(2.5),
            w.powf(-1.0),
            w.sin(),
            w.cos(),
            w.tan(),
            w.asin(),
            w.acos(),
            w.atan(),
            w.rdiv_f32(2.0),
            w.rsub_f32(2.0),
            w.div_f32(3.0),
            u.clone() + v.clone(),
            u.clone() - v.clone(),
            u.clone() / v.clone(),
            u.pow(&v),
            v.pow(&u),
            u.atan2(&v),
            v.atan2(&(u.clone() - Grad::cst(0.5))),
            Grad::mix(&u, &v, &u),
            Grad::smoothstep(&u, &v, &v.mul_f32(0.8)),
            chain,
        ]
        .iter()
        .flat_map(out)
        .collect()
    });
}

#[test]
fn grad_range_non_smooth() {
    // u - 0.32 changes sign inside the region, so every switch below
    // happens inside it: both sides' partials must be enclosed.
    range_case!("grad non-smooth", [(0.3, 0.34), (1.2, 1.25)], |x| {
        let (u, v) = (
            Grad::variable_u(x[0].clone()),
            Grad::variable_v(x[1].clone()),
        );
        let d = u.sub_f32(0.32) * v.clone();
        let other = u.rsub_f32(0.64) * v.sqr();
        [
            d.abs(),
            d.sign(),
            d.mul_f32(10.0).floor(),
            d.mul_f32(10.0).fract(),
            d.modulo(0.01),
            u.min(&other.div_f32(1.5)),
            u.max(&other.div_f32(1.5)),
            d.clamp(-0.01, 0.01),
            d.clamp(0.0, 1.0),
            Grad::step(&Grad::cst(0.0), &d),
            Grad::smoothstep(&Grad::cst(-0.01), &Grad::cst(0.01), &d),
            Grad::select(&Grad::step(&Grad::cst(0.0), &d), &u.sin(), &v.cos()),
        ]
        .iter()
        .flat_map(out)
        .collect()
    });
}

#[test]
fn grad_range_vectors() {
    // A Vec3 of Grads: the normal of a sphere patch, P = (cos u sin v, sin u sin v, cos v),
    // N = dP/du x dP/dv, normalized.
    range_case!("grad vec3", [(0.3, 0.34), (1.2, 1.25)], |x| {
        let (u, v) = (
            Grad::variable_u(x[0].clone()),
            Grad::variable_v(x[1].clone()),
        );
        let p = crate::Vec3::new(u.cos() * v.sin(), u.sin() * v.sin(), v.cos());
        let dpdu = p.map(|c| Grad::constant(c.du.clone()));
        let dpdv = p.map(|c| Grad::constant(c.dv.clone()));
        let n = dpdu.cross(&dpdv).normalize();
        let mut o: Vec<S> = n.to_array().iter().map(|c| c.f.clone()).collect();
        o.extend(p.to_array().iter().flat_map(out));
        o
    });
}
