//! The names of enum values, for messages: "GL_TEXTURE_2D", and hex only for a value no name of
//! [`super::enums`] has. build.rs reads enums.rs and writes the table (OUT_DIR/enum_names.rs),
//! so a name added there is known here too.

use super::types::GLenum;
use std::fmt;

// Every enum of enums.rs as (value, name), sorted by value; names sharing a value keep the
// order of enums.rs, which gives the older (GL 1.0) name first.
include!(concat!(env!("OUT_DIR"), "/enum_names.rs"));

/// What an argument is, which decides among the names that share its value: GL 0 is
/// GL_POINTS to glBegin, GL_ZERO to glBlendFunc, GL_NO_ERROR from glGetError, and 0x4000 is
/// GL_LIGHT0 to glEnable but GL_COLOR_BUFFER_BIT to glClear.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnumKind {
    /// An enum argument of no kind below: GL_NONE for 0, else the first name that is not a
    /// bit or a boolean.
    Enum,
    /// glBegin's mode (GL_POINTS ... GL_POLYGON).
    PrimitiveMode,
    /// A blend factor (GL_ZERO, GL_ONE, GL_SRC_ALPHA...).
    BlendFactor,
    /// What glGetError returns.
    Error,
    /// A GLboolean (GL_FALSE, GL_TRUE).
    Boolean,
    /// A bitfield (glClear's, glPushAttrib's): the names of its bits joined by " | ".
    Bits,
}

impl EnumKind {
    /// Whether `name` is one of this kind's, when several names share a value.
    fn admits(self, name: &str) -> bool {
        let is_bit = name.ends_with("_BIT") || name.ends_with("_BITS");
        let is_boolean = matches!(name, "GL_FALSE" | "GL_TRUE");
        match self {
            EnumKind::Enum | EnumKind::BlendFactor | EnumKind::Error => !is_bit && !is_boolean,
            EnumKind::PrimitiveMode => PRIMITIVE_MODES.contains(&name),
            EnumKind::Boolean => is_boolean,
            EnumKind::Bits => is_bit,
        }
    }

    /// The names this kind picks first among those it admits.
    fn preferred(self) -> &'static [&'static str] {
        match self {
            EnumKind::Enum => &["GL_NONE"],
            EnumKind::BlendFactor => &["GL_ZERO", "GL_ONE"],
            EnumKind::Error => &["GL_NO_ERROR"],
            _ => &[],
        }
    }
}

const PRIMITIVE_MODES: [&str; 10] = [
    "GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON",
];

/// An enum value as a message shows it ([`name`], [`name_as`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumName {
    value: GLenum,
    kind: EnumKind,
}

/// `value` named as an enum argument ([`EnumKind::Enum`]).
pub fn name(value: GLenum) -> EnumName {
    name_as(value, EnumKind::Enum)
}

/// `value` named as an argument of `kind`.
pub fn name_as(value: GLenum, kind: EnumKind) -> EnumName {
    EnumName { value, kind }
}

/// The names enums.rs gives `value`, in its order.
fn names_of(value: GLenum) -> impl Iterator<Item = &'static str> {
    let start = NAMES.partition_point(|&(v, _)| v < value);
    NAMES[start..].iter().take_while(move |&&(v, _)| v == value).map(|&(_, name)| name)
}

impl EnumName {
    /// The one name of the value for its kind; None when it has none (a bitfield of several
    /// bits has none of its own).
    pub fn single(&self) -> Option<&'static str> {
        let names: Vec<&'static str> = names_of(self.value).collect();
        let admitted: Vec<&'static str> = names.iter().copied().filter(|n| self.kind.admits(n)).collect();
        let preferred = self.kind.preferred().iter().copied().find(|p| admitted.contains(p));
        let fallback = if self.kind == EnumKind::Bits { None } else { names.first().copied() };
        preferred.or(admitted.first().copied()).or(fallback)
    }
}

impl fmt::Display for EnumName {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        if let Some(name) = self.single() {
            return f.write_str(name);
        }
        if self.kind == EnumKind::Bits && self.value != 0 {
            let mut rest = self.value;
            let mut parts = Vec::new();
            for bit in (0..32).map(|i| 1u32 << i).filter(|bit| self.value & bit != 0) {
                if let Some(name) = names_of(bit).find(|n| EnumKind::Bits.admits(n)) {
                    parts.push(name.to_string());
                    rest &= !bit;
                }
            }
            if rest != 0 {
                parts.push(format!("0x{rest:X}"));
            }
            return f.write_str(&parts.join(" | "));
        }
        write!(f, "0x{:04X}", self.value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::enums::*;

    #[test]
    fn a_value_with_one_name_shows_it() {
        assert_eq!(name(GL_TEXTURE_2D).to_string(), "GL_TEXTURE_2D");
        assert_eq!(name(GL_LIGHTING).to_string(), "GL_LIGHTING");
        assert_eq!(name(GL_ARRAY_BUFFER).to_string(), "GL_ARRAY_BUFFER");
        assert_eq!(name(GL_PHONG_WIN).to_string(), "GL_PHONG_WIN");
    }

    #[test]
    fn a_value_with_no_name_shows_hex() {
        assert_eq!(name(0x1234).to_string(), "0x1234");
        assert_eq!(name(0xDEAD_BEEF).to_string(), "0xDEADBEEF");
        assert_eq!(name(0x0B50 + 0x4000_0000).to_string(), "0x40000B50");
    }

    #[test]
    fn shared_values_are_named_by_the_kind_of_argument() {
        assert_eq!(name(0).to_string(), "GL_NONE");
        assert_eq!(name_as(0, EnumKind::PrimitiveMode).to_string(), "GL_POINTS");
        assert_eq!(name_as(GL_POLYGON, EnumKind::PrimitiveMode).to_string(), "GL_POLYGON");
        assert_eq!(name_as(0, EnumKind::BlendFactor).to_string(), "GL_ZERO");
        assert_eq!(name_as(1, EnumKind::BlendFactor).to_string(), "GL_ONE");
        assert_eq!(name_as(0, EnumKind::Error).to_string(), "GL_NO_ERROR");
        assert_eq!(name_as(GL_INVALID_ENUM, EnumKind::Error).to_string(), "GL_INVALID_ENUM");
        assert_eq!(name_as(1, EnumKind::Boolean).to_string(), "GL_TRUE");
        assert_eq!(name(GL_LIGHT0).to_string(), "GL_LIGHT0");
        assert_eq!(name(GL_ACCUM).to_string(), "GL_ACCUM");
        // Two names of one meaning (GL 1.2 renamed it): the older one.
        assert_eq!(name(GL_LINE_WIDTH_RANGE).to_string(), "GL_LINE_WIDTH_RANGE");
    }

    #[test]
    fn bitfields_show_their_bits() {
        assert_eq!(name_as(GL_COLOR_BUFFER_BIT, EnumKind::Bits).to_string(), "GL_COLOR_BUFFER_BIT");
        let clear = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;
        assert_eq!(name_as(clear, EnumKind::Bits).to_string(), "GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT");
        assert_eq!(name_as(GL_ALL_ATTRIB_BITS, EnumKind::Bits).to_string(), "GL_ALL_ATTRIB_BITS");
        assert_eq!(name_as(0x8000_0000 | GL_CURRENT_BIT, EnumKind::Bits).to_string(), "GL_CURRENT_BIT | 0x80000000");
    }

    #[test]
    fn the_table_is_sorted_by_value() {
        assert!(NAMES.windows(2).all(|pair| pair[0].0 <= pair[1].0));
        assert!(NAMES.len() > 800);
    }
}
