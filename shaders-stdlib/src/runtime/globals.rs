//! [`Globals`], the implicit inputs of a shader, and [`Needs`], which of them it reads.

use affine_core::{Color, Vec3};

use super::Real;

/// A set of RenderMan globals, one bit each.
///
/// ```
/// use shaders_stdlib::GlobalSet;
/// let st = GlobalSet::S.union(GlobalSet::T);
/// assert!(st.contains(GlobalSet::S) && !st.contains(GlobalSet::N));
/// assert_eq!(st.names(), vec!["s", "t"]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct GlobalSet(u32);

macro_rules! globals {
    ($($konst:ident = $bit:literal, $name:literal;)*) => {
        impl GlobalSet {
            $(
                #[doc = concat!("The global `", $name, "`.")]
                pub const $konst: GlobalSet = GlobalSet(1 << $bit);
            )*
            /// Every global with its shading-language name, in bit order.
            pub const ALL: &'static [(GlobalSet, &'static str)] = &[$((GlobalSet::$konst, $name),)*];
        }
    };
}

globals! {
    P = 0, "P"; N = 1, "N"; NG = 2, "Ng"; I = 3, "I"; E = 4, "E";
    S = 5, "s"; T = 6, "t"; U = 7, "u"; V = 8, "v"; DU = 9, "du"; DV = 10, "dv";
    DPDU = 11, "dPdu"; DPDV = 12, "dPdv"; CS = 13, "Cs"; OS = 14, "Os"; L = 15, "L"; CL = 16, "Cl";
}

impl GlobalSet {
    /// No globals.
    pub const EMPTY: GlobalSet = GlobalSet(0);

    /// Both sets.
    pub const fn union(self, o: GlobalSet) -> GlobalSet {
        GlobalSet(self.0 | o.0)
    }

    /// Whether every global of `o` is in `self`.
    pub const fn contains(self, o: GlobalSet) -> bool {
        self.0 & o.0 == o.0
    }

    /// Whether the set is empty.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The shading-language names of the members, in bit order.
    pub fn names(self) -> Vec<&'static str> {
        GlobalSet::ALL
            .iter()
            .filter(|(g, _)| self.contains(*g))
            .map(|(_, n)| *n)
            .collect()
    }
}

/// Which carrier the derivative globals come as.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum DerivKind {
    /// RenderMan's divided-difference triples, [`affine_core::Deriv`] (the default).
    #[default]
    Deriv,
    /// Automatic differentiation, [`affine_core::Grad`] (`#[derivatives(grad)]`).
    Grad,
}

/// What a shader reads: a constant the surface consults to compute only those globals.
///
/// ```
/// use shaders_stdlib::{shader, DerivKind, GlobalSet, Shader};
///
/// shader! {
///     /// A bump of `s` by its derivative.
///     pub surface slope() { Ci = color(Du(s * s), 0.0, 0.0); }
/// }
/// let needs = Slope::NEEDS;
/// assert!(needs.read.contains(GlobalSet::S) && needs.read.contains(GlobalSet::DU));
/// assert_eq!(needs.deriv, GlobalSet::S); // only `s` comes as a divided-difference triple
/// assert_eq!(needs.kind, DerivKind::Deriv);
/// assert_eq!(needs.read.names(), ["s", "du"]);
/// assert!(!needs.spaces); // no `transform`: the surface's spaces are not computed
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Needs {
    /// Every global the shader reads (through helpers and built-ins too).
    pub read: GlobalSet,
    /// The globals it needs with derivatives (read inside the derivative cone); the
    /// surface supplies them as a `Globals<Deriv<S>>` or `Globals<Grad<S>>`.
    pub deriv: GlobalSet,
    /// Which derivative carrier `deriv` is wanted as.
    pub kind: DerivKind,
    /// Whether the shader maps between coordinate systems (`transform` and its
    /// kin): only then does the input carry the surface's [`Spaces`](crate::Spaces)
    /// (otherwise every space is world space, and nothing reads them).
    pub spaces: bool,
}

/// RenderMan's implicit shader inputs at one shading point, or over one region.
///
/// A surface fills the globals the shader's [`Needs`] lists; the others may hold
/// anything (the reference surfaces leave them zero). Vectors are in one common
/// space (the surfaces' "current" space).
#[derive(Clone, Debug, PartialEq)]
pub struct Globals<S> {
    /// `P`: the surface position.
    pub p: Vec3<S>,
    /// `N`: the shading normal.
    pub n: Vec3<S>,
    /// `Ng`: the geometric normal.
    pub ng: Vec3<S>,
    /// `I`: the incident ray direction, `P - E` (not normalized).
    pub i: Vec3<S>,
    /// `E`: the eye position.
    pub e: Vec3<S>,
    /// `s`: texture coordinate.
    pub s: S,
    /// `t`: texture coordinate.
    pub t: S,
    /// `u`: surface parameter.
    pub u: S,
    /// `v`: surface parameter.
    pub v: S,
    /// `du`: the step in `u` (divided differences use it).
    pub du: S,
    /// `dv`: the step in `v`.
    pub dv: S,
    /// `dPdu`: the derivative of `P` in `u`.
    pub dpdu: Vec3<S>,
    /// `dPdv`: the derivative of `P` in `v`.
    pub dpdv: Vec3<S>,
    /// `Cs`: the surface colour.
    pub cs: Color<S>,
    /// `Os`: the surface opacity.
    pub os: Color<S>,
    /// `L`: the direction from `P` towards the first non-ambient light.
    pub l: Vec3<S>,
    /// `Cl`: that light's colour.
    pub cl: Color<S>,
    /// The surface's promise that `N` has length 1 at every point (the sphere's
    /// and the plane's do; `false`, the default, promises nothing). Then
    /// `normalize(N)` is `N` itself in exact arithmetic, and the generated code
    /// takes `N` with its components known to lie in `[-1, 1]`
    /// ([`unit_normal`](crate::runtime::lang::unit_normal)) instead of dividing
    /// by an enclosure of its length, which only widens it.
    pub unit_normal: bool,
}

impl<S: Real> Globals<S> {
    /// Every global zero (`Cs`, `Os` white).
    #[inline]
    pub fn zero() -> Self {
        let z = || S::cst(0.0);
        let v = || Vec3::new(z(), z(), z());
        Globals {
            p: v(),
            n: v(),
            ng: v(),
            i: v(),
            e: v(),
            s: z(),
            t: z(),
            u: z(),
            v: z(),
            du: z(),
            dv: z(),
            dpdu: v(),
            dpdv: v(),
            cs: Color::cst(1.0, 1.0, 1.0),
            os: Color::cst(1.0, 1.0, 1.0),
            l: v(),
            cl: Color::cst(0.0, 0.0, 0.0),
            unit_normal: false,
        }
    }
}
