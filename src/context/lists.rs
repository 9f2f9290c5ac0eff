//! Display lists: the named lists, the one being compiled, glCallList(s) and the list base.

use super::command::{Command, ListOffsets};
use super::get::Values;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::{GLenum, GLuint};
use std::collections::BTreeMap;
use std::sync::Arc;

/// GL_MAX_LIST_NESTING: how deep glCallList may nest while lists execute (Mesa's value too).
pub const MAX_LIST_NESTING: u32 = 64;

/// A list being compiled between glNewList and glEndList.
#[derive(Debug)]
struct Compiling {
    name: GLuint,
    mode: GLenum,
    commands: Vec<Command>,
}

/// Every list name in use, the list being compiled and the playback depth.
#[derive(Debug, Default)]
pub struct DisplayLists {
    /// The lists defined by glEndList. Shared so that a list plays back while the map stays
    /// borrowable.
    lists: BTreeMap<GLuint, Arc<[Command]>>,
    /// Names glGenLists reserved (as empty lists), first to last inclusive, keyed by the
    /// first: spans rather than one entry a name, so that reserving INT_MAX names costs what
    /// reserving one does. A name may be in a span and in `lists` at once; `lists` wins.
    reserved: BTreeMap<GLuint, GLuint>,
    compiling: Option<Compiling>,
    /// glListBase, added to each name glCallLists is given.
    pub base: GLuint,
    /// How many glCallList are executing inside one another.
    depth: u32,
    /// The highest name ever given a list (deleting it does not lower this).
    highest_name: GLuint,
}

impl DisplayLists {
    /// Whether calls are being recorded (between glNewList and glEndList).
    #[inline(always)]
    pub fn is_compiling(&self) -> bool {
        self.compiling.is_some()
    }

    /// The first of `count` consecutive unused names, or 0 when there is no such block. Like
    /// Mesa (measured through OSMesa: deleted names are not handed out again while there is
    /// room), names come from above the highest name ever used; only when that runs out are
    /// the gaps searched.
    fn free_block(&self, count: u32) -> GLuint {
        let above = self.highest_name.saturating_add(1);
        if above.checked_add(count - 1).is_some() {
            return above;
        }
        let mut candidate: GLuint = 1;
        for (first, last) in self.used_spans() {
            if first >= candidate && first - candidate >= count {
                break;
            }
            candidate = candidate.max(last.saturating_add(1));
        }
        if candidate.checked_add(count - 1).is_some() { candidate } else { 0 }
    }

    /// Every name in use, as spans (first, last) in increasing order of their first names.
    fn used_spans(&self) -> Vec<(GLuint, GLuint)> {
        let mut spans: Vec<(GLuint, GLuint)> = self.lists.keys().map(|&name| (name, name)).chain(self.reserved.iter().map(|(&f, &l)| (f, l))).collect();
        spans.sort_unstable();
        spans
    }

    fn insert(&mut self, name: GLuint, list: Arc<[Command]>) {
        self.highest_name = self.highest_name.max(name);
        self.lists.insert(name, list);
    }

    fn reserve(&mut self, first: GLuint, last: GLuint) {
        self.highest_name = self.highest_name.max(last);
        self.reserved.insert(first, last);
    }

    fn is_reserved(&self, name: GLuint) -> bool {
        self.reserved.range(..=name).next_back().is_some_and(|(_, &last)| name <= last)
    }

    fn is_used(&self, name: GLuint) -> bool {
        self.lists.contains_key(&name) || self.is_reserved(name)
    }

    /// Frees the names first..=last, whether defined or reserved.
    fn remove(&mut self, first: GLuint, last: GLuint) {
        let doomed: Vec<GLuint> = self.lists.range(first..=last).map(|(&k, _)| k).collect();
        for name in doomed {
            self.lists.remove(&name);
        }
        let overlapping: Vec<(GLuint, GLuint)> =
            self.reserved.range(..=last).rev().take_while(|(_, &l)| l >= first).map(|(&f, &l)| (f, l)).collect();
        for (f, l) in overlapping {
            self.reserved.remove(&f);
            if f < first {
                self.reserved.insert(f, first - 1);
            }
            if l > last {
                self.reserved.insert(last + 1, l);
            }
        }
    }

    /// glGet values for the list state.
    pub fn get(&self, pname: GLenum) -> Option<Values> {
        let index = self.compiling.as_ref().map_or(0, |c| c.name);
        let mode = self.compiling.as_ref().map_or(0, |c| c.mode);
        Some(match pname {
            GL_LIST_BASE => Values::ints(&[self.base as i32]),
            GL_LIST_INDEX => Values::ints(&[index as i32]),
            GL_LIST_MODE => Values::ints(&[mode as i32]),
            _ => return None,
        })
    }
}

impl Context {
    /// The way every recordable call enters the context: recorded while compiling a list,
    /// executed otherwise (or both under GL_COMPILE_AND_EXECUTE).
    #[inline(always)]
    pub fn submit(&mut self, command: Command) {
        if self.lists.is_compiling() {
            return self.record(command);
        }
        command.execute(self);
    }

    #[inline(never)]
    fn record(&mut self, command: Command) {
        let Some(compiling) = self.lists.compiling.as_mut() else { return };
        let execute = compiling.mode == GL_COMPILE_AND_EXECUTE;
        if execute {
            compiling.commands.push(command.clone());
            command.execute(self);
        } else {
            compiling.commands.push(command);
        }
    }

    pub fn new_list(&mut self, name: GLuint, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if name == 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if !matches!(mode, GL_COMPILE | GL_COMPILE_AND_EXECUTE) {
            return self.record_error(GL_INVALID_ENUM);
        }
        if self.lists.is_compiling() {
            return self.record_error(GL_INVALID_OPERATION);
        }
        self.lists.compiling = Some(Compiling { name, mode, commands: Vec::new() });
    }

    /// glEndList: the compiled list replaces any list of the same name.
    pub fn end_list(&mut self) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(done) = self.lists.compiling.take() else {
            return self.record_error(GL_INVALID_OPERATION);
        };
        self.lists.insert(done.name, done.commands.into());
    }

    /// glCallList: runs the list's commands; an unknown name does nothing, and calls nested
    /// deeper than GL_MAX_LIST_NESTING are ignored.
    pub fn call_list(&mut self, name: GLuint) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(list) = self.lists.lists.get(&name).cloned() else { return };
        self.lists.depth += 1;
        let mut commands = list.iter();
        while let Some(command) = commands.next() {
            if matches!(command, Command::Begin { .. }) && self.in_begin_end() {
                // A primitive of the list inside the caller's glBegin/glEnd: Mesa refuses it
                // whole (GL_INVALID_OPERATION, none of its vertices drawn).
                self.record_error(GL_INVALID_OPERATION);
                commands.by_ref().find(|c| matches!(c, Command::End {}));
                continue;
            }
            command.clone().execute(self);
        }
        self.lists.depth -= 1;
    }

    /// glCallLists, with the list base added now (when the call executes), as GL says.
    pub fn call_lists(&mut self, offsets: ListOffsets) {
        match offsets {
            Err(error) => self.record_error(error),
            Ok(offsets) => {
                for &offset in offsets.iter() {
                    self.call_list(self.lists.base.wrapping_add(offset));
                }
            }
        }
    }

    pub fn list_base(&mut self, base: GLuint) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.lists.base = base;
    }

    /// glGenLists: reserves `range` consecutive names (as empty lists) and returns the first.
    pub fn gen_lists(&mut self, range: i32) -> GLuint {
        if self.refuse_inside_begin_end() {
            return 0;
        }
        if range < 0 {
            self.record_error(GL_INVALID_VALUE);
            return 0;
        }
        if range == 0 {
            return 0;
        }
        let first = self.lists.free_block(range as u32);
        if first != 0 {
            self.lists.reserve(first, first + (range as u32 - 1));
        }
        first
    }

    pub fn delete_lists(&mut self, first: GLuint, range: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if range < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        let last = first.saturating_add((range as u32).saturating_sub(1));
        if range > 0 {
            self.lists.remove(first, last);
        }
    }

    pub fn is_list(&mut self, name: GLuint) -> bool {
        if self.refuse_inside_begin_end() {
            return false;
        }
        self.lists.is_used(name)
    }
}

/// Reads glCallLists' `n` names of C type `ty` from `lists` into offsets from the list base.
/// GL_2_BYTES.. GL_4_BYTES are big-endian unsigned bytes; floats are truncated to integers.
///
/// # Safety
/// `lists` must point to `n` values of type `ty` (it may be null when `n` is 0).
pub unsafe fn read_list_offsets(n: i32, ty: GLenum, lists: *const u8) -> ListOffsets {
    if n < 0 {
        return Err(GL_INVALID_VALUE);
    }
    let size = match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return Err(GL_INVALID_ENUM),
    };
    if lists.is_null() {
        return Ok(Arc::new([]));
    }
    let offsets = (0..n as usize)
        .map(|i| {
            let at = lists.add(i * size);
            let bytes = |k: usize| (0..k).fold(0u32, |acc, j| (acc << 8) | *at.add(j) as u32);
            match ty {
                GL_BYTE => *(at as *const i8) as i32 as u32,
                GL_UNSIGNED_BYTE => *at as u32,
                GL_SHORT => (at as *const i16).read_unaligned() as i32 as u32,
                GL_UNSIGNED_SHORT => (at as *const u16).read_unaligned() as u32,
                GL_INT => (at as *const i32).read_unaligned() as u32,
                GL_UNSIGNED_INT => (at as *const u32).read_unaligned(),
                GL_FLOAT => (at as *const f32).read_unaligned() as i32 as u32,
                _ => bytes(size),
            }
        })
        .collect();
    Ok(offsets)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_names_skip_deleted_ones_while_there_is_room() {
        let mut lists = DisplayLists::default();
        lists.insert(1, Arc::new([]));
        lists.insert(5, Arc::new([]));
        lists.lists.remove(&5);
        assert_eq!(lists.free_block(2), 6);
        lists.insert(u32::MAX - 1, Arc::new([]));
        assert_eq!(lists.free_block(1), u32::MAX);
        assert_eq!(lists.free_block(3), 2, "the gap after 1");
    }

    #[test]
    fn reserved_spans_are_names_in_use_until_deleted() {
        let mut c = Context::new(4, 4);
        assert_eq!(c.gen_lists(i32::MAX), 1);
        assert!(c.is_list(1) && c.is_list(i32::MAX as u32) && !c.is_list(i32::MAX as u32 + 1));
        assert_eq!(c.gen_lists(i32::MAX), i32::MAX as u32 + 1);
        assert_eq!(c.gen_lists(2), 0, "one name is left, at u32::MAX");
        c.delete_lists(10, 5);
        assert!(c.is_list(9) && !c.is_list(10) && !c.is_list(14) && c.is_list(15));
        assert_eq!(c.gen_lists(5), 10, "the gap");
        c.delete_lists(1, i32::MAX);
        assert!(!c.is_list(1) && !c.is_list(i32::MAX as u32) && c.is_list(i32::MAX as u32 + 1));
        assert_eq!(c.lists.reserved.len(), 1);
    }

    #[test]
    fn multi_byte_names_are_big_endian() {
        let data = [1u8, 2, 3, 4, 5, 6];
        let got = unsafe { read_list_offsets(3, GL_2_BYTES, data.as_ptr()) }.unwrap();
        assert_eq!(&*got, &[0x0102, 0x0304, 0x0506]);
        let got = unsafe { read_list_offsets(2, GL_3_BYTES, data.as_ptr()) }.unwrap();
        assert_eq!(&*got, &[0x010203, 0x040506]);
        let got = unsafe { read_list_offsets(1, GL_4_BYTES, data.as_ptr()) }.unwrap();
        assert_eq!(&*got, &[0x01020304]);
    }

    #[test]
    fn signed_and_float_names() {
        let bytes = [-1i8, 5];
        let got = unsafe { read_list_offsets(2, GL_BYTE, bytes.as_ptr() as *const u8) }.unwrap();
        assert_eq!(&*got, &[u32::MAX, 5]);
        let floats = [2.75f32, 7.0];
        let got = unsafe { read_list_offsets(2, GL_FLOAT, floats.as_ptr() as *const u8) }.unwrap();
        assert_eq!(&*got, &[2, 7]);
    }

    #[test]
    fn bad_count_and_type_are_errors_for_later() {
        assert_eq!(unsafe { read_list_offsets(-1, GL_INT, std::ptr::null()) }, Err(GL_INVALID_VALUE));
        assert_eq!(unsafe { read_list_offsets(1, GL_DOUBLE, std::ptr::null()) }, Err(GL_INVALID_ENUM));
    }
}
