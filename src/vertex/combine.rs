//! GL_COMBINE texture environments (ARB_texture_env_combine, _crossbar and _dot3, as GL 1.3
//! and 1.4 have them): an RGB and an alpha function of up to three arguments each, every
//! argument a source (the unit's texel or another unit's, the constant colour, the primary
//! colour, the previous unit's result) through an operand, the results scaled by 1, 2 or 4.

/// GL_COMBINE's function of its arguments (GL 1.4 table 3.20), for RGB or for alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineFunction {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    /// 4 ((r0 - 1/2)(r1 - 1/2) + (g0 - 1/2)(g1 - 1/2) + (b0 - 1/2)(b1 - 1/2)) in every
    /// channel of RGB.
    Dot3Rgb,
    /// The same, in alpha too (the alpha function is then unused).
    Dot3Rgba,
}

/// Where a combine argument comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineSource {
    /// The texel of the stage of this index among the shader's stages (the unit's own, or
    /// another unit's: GL_TEXTUREn, the 1.4 crossbar).
    Texel(usize),
    /// GL_TEXTURE_ENV_COLOR.
    Constant,
    PrimaryColor,
    /// The previous unit's result (the primary colour on the first).
    Previous,
    /// GL_ZERO and GL_ONE, which Mesa takes (ATI_texture_env_combine3).
    Zero,
    One,
}

/// GL_OPERANDn: a source's colour or alpha, or one minus it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineOperand {
    Color,
    OneMinusColor,
    Alpha,
    OneMinusAlpha,
}

/// One argument of a combine function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CombineArg {
    pub source: CombineSource,
    pub operand: CombineOperand,
}

/// A GL_COMBINE environment: the RGB and alpha functions, their three arguments each, and
/// the scales of their results (1, 2 or 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    pub rgb: CombineFunction,
    pub alpha: CombineFunction,
    pub rgb_args: [CombineArg; 3],
    pub alpha_args: [CombineArg; 3],
    pub rgb_scale: f32,
    pub alpha_scale: f32,
}

/// What a combine argument may read: the previous result, the primary colour, the texels
/// of the shader's stages.
pub struct CombineInputs<'a> {
    pub previous: [f32; 4],
    pub primary: [f32; 4],
    pub texels: &'a [[f32; 4]],
}

impl CombineFunction {
    /// How many of the three arguments the function reads.
    pub fn arguments(self) -> usize {
        match self {
            CombineFunction::Replace => 1,
            CombineFunction::Interpolate => 3,
            _ => 2,
        }
    }
}

impl Combine {
    /// The previous colour unchanged: the environment of a unit that blends as if disabled.
    pub const PASS_THROUGH: Combine = {
        let previous = CombineArg { source: CombineSource::Previous, operand: CombineOperand::Color };
        let previous_alpha = CombineArg { source: CombineSource::Previous, operand: CombineOperand::Alpha };
        Combine {
            rgb: CombineFunction::Replace,
            alpha: CombineFunction::Replace,
            rgb_args: [previous; 3],
            alpha_args: [previous_alpha; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
        }
    };

    /// The environment's result of `inputs`, with constant colour `constant` (unclamped).
    #[inline]
    pub fn apply(&self, inputs: &CombineInputs, constant: [f32; 4]) -> [f32; 4] {
        let source = |s: CombineSource| match s {
            CombineSource::Texel(i) => inputs.texels.get(i).copied().unwrap_or([0.0; 4]),
            CombineSource::Constant => constant,
            CombineSource::PrimaryColor => inputs.primary,
            CombineSource::Previous => inputs.previous,
            CombineSource::Zero => [0.0; 4],
            CombineSource::One => [1.0; 4],
        };
        let rgb_args = self.rgb_args.map(|a| {
            let c = source(a.source);
            match a.operand {
                CombineOperand::Color => [c[0], c[1], c[2]],
                CombineOperand::OneMinusColor => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
                CombineOperand::Alpha => [c[3]; 3],
                CombineOperand::OneMinusAlpha => [1.0 - c[3]; 3],
            }
        });
        let alpha_args = self.alpha_args.map(|a| {
            let c = source(a.source)[3];
            if matches!(a.operand, CombineOperand::OneMinusAlpha | CombineOperand::OneMinusColor) { 1.0 - c } else { c }
        });
        let rgb: [f32; 3] = match self.rgb {
            CombineFunction::Dot3Rgb | CombineFunction::Dot3Rgba => [dot3(&rgb_args); 3],
            function => std::array::from_fn(|c| combined(function, [rgb_args[0][c], rgb_args[1][c], rgb_args[2][c]])),
        };
        // DOT3_RGBA's alpha is the dot product, still scaled by ALPHA_SCALE (GL 1.4 section
        // 3.8.13; softpipe measured so).
        let alpha = match self.rgb {
            CombineFunction::Dot3Rgba => rgb[0],
            _ => combined(self.alpha, alpha_args),
        };
        [rgb[0] * self.rgb_scale, rgb[1] * self.rgb_scale, rgb[2] * self.rgb_scale, alpha * self.alpha_scale]
    }
}

/// A combine function of one channel's three arguments (the dot products aside).
#[inline]
fn combined(function: CombineFunction, a: [f32; 3]) -> f32 {
    match function {
        CombineFunction::Replace => a[0],
        CombineFunction::Modulate => a[0] * a[1],
        CombineFunction::Add => a[0] + a[1],
        CombineFunction::AddSigned => a[0] + a[1] - 0.5,
        CombineFunction::Interpolate => a[0] * a[2] + a[1] * (1.0 - a[2]),
        CombineFunction::Subtract => a[0] - a[1],
        CombineFunction::Dot3Rgb | CombineFunction::Dot3Rgba => a[0],
    }
}

/// DOT3's 4 ((a - 1/2) . (b - 1/2)) of the first two arguments, as Mesa's fixed-function
/// shader computes it: (2a - 1) . (2b - 1).
#[inline]
fn dot3(args: &[[f32; 3]; 3]) -> f32 {
    (0..3).map(|c| (args[0][c] * 2.0 - 1.0) * (args[1][c] * 2.0 - 1.0)).sum()
}


#[cfg(test)]
mod tests {
    use super::*;

    fn arg(source: CombineSource, operand: CombineOperand) -> CombineArg {
        CombineArg { source, operand }
    }

    fn combine(rgb: CombineFunction, alpha: CombineFunction, args: [CombineArg; 3]) -> Combine {
        Combine { rgb, alpha, rgb_args: args, alpha_args: args, rgb_scale: 1.0, alpha_scale: 1.0 }
    }

    #[test]
    fn each_function_of_table_3_20() {
        use CombineFunction::*;
        use CombineOperand::*;
        let args = [arg(CombineSource::Texel(0), Color), arg(CombineSource::Previous, Color), arg(CombineSource::Constant, Alpha)];
        let inputs = CombineInputs { previous: [0.5, 0.25, 1.0, 0.5], primary: [0.0; 4], texels: &[[1.0, 0.5, 0.25, 0.75]] };
        let constant = [0.0, 0.0, 0.0, 0.25];
        let cases = [
            (Replace, [1.0, 0.5, 0.25, 0.75]),
            (Modulate, [0.5, 0.125, 0.25, 0.375]),
            (Add, [1.5, 0.75, 1.25, 1.25]),
            (AddSigned, [1.0, 0.25, 0.75, 0.75]),
            (Interpolate, [0.625, 0.3125, 0.8125, 0.5625]),
            (Subtract, [0.5, 0.25, -0.75, 0.25]),
        ];
        for (function, expected) in cases {
            assert_eq!(combine(function, function, args).apply(&inputs, constant), expected, "{function:?}");
        }
        // (2 * 1 - 1)(2 * 0.5 - 1) + (2 * 0.5 - 1)(2 * 0.25 - 1) + (2 * 0.25 - 1)(2 * 1 - 1) = -0.5
        assert_eq!(combine(Dot3Rgb, Replace, args).apply(&inputs, constant), [-0.5, -0.5, -0.5, 0.75]);
        assert_eq!(combine(Dot3Rgba, Replace, args).apply(&inputs, constant), [-0.5; 4]);
    }

    #[test]
    fn operands_and_scales() {
        use CombineOperand::*;
        let inputs = CombineInputs { previous: [0.25, 0.5, 0.75, 0.125], primary: [0.0; 4], texels: &[] };
        let one = |operand| arg(CombineSource::Previous, operand);
        let mut c = combine(CombineFunction::Replace, CombineFunction::Replace, [one(OneMinusColor), one(Color), one(Color)]);
        c.alpha_args[0] = one(OneMinusAlpha);
        c.rgb_scale = 2.0;
        c.alpha_scale = 4.0;
        assert_eq!(c.apply(&inputs, [0.0; 4]), [1.5, 1.0, 0.5, 3.5]);
        c.rgb_args[0] = one(Alpha);
        c.alpha_args[0] = arg(CombineSource::One, Alpha);
        assert_eq!(c.apply(&inputs, [0.0; 4]), [0.25, 0.25, 0.25, 4.0]);
    }
}
