//! The built-in functions by name: the [`Builtin`] enum, apart from the catalogue so
//! that the IR (`ast.rs`) and the catalogue (`analyze/builtins.rs`, which gives each
//! its signature and the globals it reads) both use it without importing each other.

macro_rules! builtins {
    ($($variant:ident => $name:literal,)*) => {
        /// A built-in function of the shading language.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        #[allow(missing_docs)]
        pub enum Builtin { $($variant,)* }

        impl Builtin {
            /// Every built-in.
            pub const ALL: &'static [Builtin] = &[$(Builtin::$variant,)*];
            /// The name in shader bodies.
            pub fn name(self) -> &'static str {
                match self { $(Builtin::$variant => $name,)* }
            }
        }
    };
}

builtins! {
    Abs => "abs", Sign => "sign", Floor => "floor", Ceil => "ceil", Round => "round",
    Fract => "fract", Sqrt => "sqrt", Inversesqrt => "inversesqrt", Exp => "exp", Log => "log",
    Sin => "sin", Cos => "cos", Tan => "tan", Asin => "asin", Acos => "acos", Atan => "atan",
    Radians => "radians", Degrees => "degrees",
    Min => "min", Max => "max", Pow => "pow", Modulo => "modulo", Step => "step",
    Clamp => "clamp", Smoothstep => "smoothstep", Mix => "mix",
    Dot => "dot", Cross => "cross", Length => "length", Distance => "distance",
    Normalize => "normalize", Faceforward => "faceforward", Reflect => "reflect", Refract => "refract",
    Color => "color", Point => "point", Vector => "vector", Normal => "normal",
    Ambient => "ambient", Diffuse => "diffuse", Specular => "specular", Phong => "phong",
    Du => "Du", Dv => "Dv", Deriv => "Deriv", Calculatenormal => "calculatenormal", Area => "area",
    Filterstep => "filterstep", Spline => "spline",
    Transform => "transform", Vtransform => "vtransform", Ntransform => "ntransform",
    Fresnel => "fresnel", Xcomp => "xcomp", Ycomp => "ycomp", Zcomp => "zcomp",
    Noise => "noise", Vnoise => "vnoise", Cnoise => "cnoise", Snoise => "snoise",
    Cellnoise => "cellnoise", Pnoise => "pnoise", Turbulence => "turbulence", Fbm => "fbm",
}
