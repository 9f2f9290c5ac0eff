//! Occlusion queries (GL 1.5, GL_ARB_occlusion_query): glGenQueries, glDeleteQueries,
//! glIsQuery, glBeginQuery/glEndQuery of GL_SAMPLES_PASSED, glGetQueryiv and
//! glGetQueryObject{i,ui}v, with the errors Mesa records.
//!
//! While a query is active the derived fragment operations count the fragments that pass the
//! depth and stencil tests ([`SampleCounter`]); so do pixel rectangles. A result is read after
//! the framebuffer has drawn what was queued, so it is always available when asked for.

use super::get::Values;
use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::{GLenum, GLuint};
use crate::raster::SampleCounter;
use std::collections::HashMap;

/// The bits of a GL_SAMPLES_PASSED count (GL_QUERY_COUNTER_BITS), as softpipe answers.
const COUNTER_BITS: i32 = 64;

/// A query object: made by glBeginQuery (a name glGenQueries gave is not one until then).
#[derive(Debug)]
struct QueryObject {
    /// The samples counted while it was last active, once it has ended.
    result: u64,
}

/// The query names of a context, its objects and the active query.
#[derive(Debug, Default)]
pub struct Queries {
    /// The names in use: `None` for a name glGenQueries gave that no glBeginQuery has used.
    names: HashMap<GLuint, Option<QueryObject>>,
    /// The highest name ever given: as for buffers, Mesa gives out the names above it.
    highest: GLuint,
    /// The GL_SAMPLES_PASSED query between its glBeginQuery and glEndQuery.
    active: Option<(GLuint, SampleCounter)>,
}

impl Queries {
    /// The active query's count, which the derived fragment operations add to.
    pub fn active_counter(&self) -> Option<SampleCounter> {
        self.active.as_ref().map(|(_, counter)| counter.clone())
    }

    /// Counts `samples` passed fragments toward the active query, if any (pixel rectangles).
    pub fn count_samples(&self, samples: u64) {
        if let Some((_, counter)) = &self.active {
            counter.add(samples);
        }
    }
}

impl Context {
    pub fn gen_queries(&mut self, n: i32) -> Vec<GLuint> {
        if self.refuse_inside_begin_end() {
            return Vec::new();
        }
        let Ok(n) = u32::try_from(n) else {
            self.record_error(GL_INVALID_VALUE);
            return Vec::new();
        };
        if n == 0 {
            return Vec::new();
        }
        let q = &mut self.queries;
        let first = q.highest.wrapping_add(1);
        let Some(last) = first.checked_add(n - 1).filter(|_| first != 0) else {
            self.record_error(GL_OUT_OF_MEMORY);
            return Vec::new();
        };
        let mut names = Vec::new();
        if names.try_reserve_exact(n as usize).is_err() || q.names.try_reserve(n as usize).is_err() {
            self.record_error(GL_OUT_OF_MEMORY);
            return names;
        }
        names.extend(first..=last);
        q.names.extend(names.iter().map(|&name| (name, None)));
        q.highest = last;
        names
    }

    /// glDeleteQueries: deleting the active query ends it first, as in Mesa.
    pub fn delete_queries(&mut self, names: &[GLuint], n: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if n < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        for &name in names.iter().filter(|&&name| name != 0) {
            if self.queries.active.as_ref().is_some_and(|(active, _)| *active == name) {
                self.queries.active = None;
                self.invalidate(Derived::DrawState);
            }
            self.queries.names.remove(&name);
        }
    }

    /// glIsQuery: a name glBeginQuery has made an object of, not deleted since.
    pub fn is_query(&mut self, name: GLuint) -> bool {
        if self.refuse_inside_begin_end() {
            return false;
        }
        matches!(self.queries.names.get(&name), Some(Some(_)))
    }

    pub fn begin_query(&mut self, target: GLenum, name: GLuint) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if target != GL_SAMPLES_PASSED {
            return self.record_error(GL_INVALID_ENUM);
        }
        if name == 0 || self.queries.active.is_some() {
            return self.record_error(GL_INVALID_OPERATION);
        }
        // A name never generated becomes a query too (Mesa's compatibility contexts allow it).
        *self.queries.names.entry(name).or_insert(None) = Some(QueryObject { result: 0 });
        self.queries.highest = self.queries.highest.max(name);
        self.queries.active = Some((name, SampleCounter::default()));
        self.invalidate(Derived::DrawState);
    }

    pub fn end_query(&mut self, target: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if target != GL_SAMPLES_PASSED {
            return self.record_error(GL_INVALID_ENUM);
        }
        let Some((name, counter)) = self.queries.active.take() else {
            return self.record_error(GL_INVALID_OPERATION);
        };
        self.invalidate(Derived::DrawState);
        // The primitives drawn while it was active are counted when drawn.
        self.framebuffer.finish();
        if let Some(Some(object)) = self.queries.names.get_mut(&name) {
            object.result = counter.samples();
        }
    }

    /// glGetQueryiv.
    pub fn get_query(&mut self, target: GLenum, pname: GLenum) -> Option<Values> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        if target != GL_SAMPLES_PASSED {
            self.record_error(GL_INVALID_ENUM);
            return None;
        }
        match pname {
            GL_QUERY_COUNTER_BITS => Some(Values::ints(&[COUNTER_BITS])),
            GL_CURRENT_QUERY => Some(Values::ints(&[self.queries.active.as_ref().map_or(0, |(name, _)| *name as i32)])),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                None
            }
        }
    }

    /// glGetQueryObject{i,ui}v, before conversion to the caller's type: the result or whether
    /// it is available (always, see the module's comment). The active query, and a name that
    /// is not a query object, are GL_INVALID_OPERATION.
    pub fn get_query_object(&mut self, name: GLuint, pname: GLenum) -> Option<u64> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let active = self.queries.active.as_ref().is_some_and(|(active, _)| *active == name);
        let Some(Some(object)) = self.queries.names.get(&name).filter(|_| !active) else {
            self.record_error(GL_INVALID_OPERATION);
            return None;
        };
        match pname {
            GL_QUERY_RESULT => Some(object.result),
            GL_QUERY_RESULT_AVAILABLE => Some(1),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                None
            }
        }
    }
}
