//! The API description: what src/abi/gl.api and src/glut/glut.api say, read into plain values.
//!
//! Shared by build.rs (which writes the entry points, the display-list commands, the lookup
//! tables and the headers from it) and by the tests that check the library and the docs
//! against it, so both read the files the same way. The format is described at the top of
//! src/abi/gl.api.

// build.rs and the tests each use a part of this module.
#![allow(dead_code)]

use std::collections::HashMap;

/// One description file, read and checked.
#[derive(Debug, Default)]
pub struct Api {
    pub sections: Vec<Section>,
    pub commands: Vec<CommandDecl>,
    pub entries: Vec<Entry>,
}

/// A `[kind NAME]` line: what the entries below it belong to.
#[derive(Debug, Clone)]
pub struct Section {
    pub kind: SectionKind,
    pub name: String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SectionKind {
    /// A GL version (or GL_ARB_imaging): gl.h defines its macro, enums and PFN types itself.
    Core,
    /// An extension's names for core functions: gl.h declares the functions, and leaves the
    /// extension's macro, enums and PFN types to glext.h.
    Extension,
    /// GLX functions: exported, declared by the system's glx.h, and callable with no context.
    Glx,
    /// GLUT functions (freeglut's headers).
    Glut,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Param {
    pub name: String,
    /// The Rust spelling of the C type (`GLenum`, `*const GLfloat`, `Option<unsafe extern "C" fn()>`).
    pub ty: String,
}

/// One exported function.
#[derive(Debug, Clone)]
pub struct Entry {
    pub name: String,
    pub params: Vec<Param>,
    pub ret: Option<String>,
    /// Written `unsafe glName(...)`: the call reads memory through pointers given earlier.
    pub marked_unsafe: bool,
    pub how: How,
    pub section: usize,
    /// The line's trailing comment, which becomes the function's documentation.
    pub doc: Option<String>,
    pub line: usize,
}

/// What an entry point does.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum How {
    /// Builds this display-list command from the arguments (`field: expression`).
    Record { command: String, fields: Vec<(String, String)> },
    /// Runs a Rust expression (on the current context `ctx`, in GL sections).
    Run(String),
    /// Calls another entry point: with `args`, or with its own arguments (converted with `as`
    /// where the types differ).
    Forward { target: String, args: Option<String> },
    /// Not implemented yet: refused with GL_INVALID_OPERATION.
    Stub,
    /// Not implemented yet, and GL records no error for it: nothing glint draws would change.
    Ignored,
}

/// A `command Name { field: Type, ... } => method(args) [fast method(args)]` line.
#[derive(Debug, Clone)]
pub struct CommandDecl {
    pub name: String,
    pub fields: Vec<Param>,
    /// The context method call that carries the command out, e.g. `begin(mode)`.
    pub execute: String,
    /// The per-vertex fast path: a context method that takes the call without the checks and
    /// says whether it did (see abi::dispatch::try_with_context).
    pub fast: Option<String>,
    pub doc: Option<String>,
    pub line: usize,
}

impl Entry {
    /// Whether the Rust function is `unsafe`: it takes a raw pointer, or is marked so.
    pub fn is_unsafe(&self) -> bool {
        self.marked_unsafe || self.params.iter().any(|p| p.ty.contains('*'))
    }
}

impl Api {
    pub fn entry(&self, name: &str) -> Option<&Entry> {
        self.entries.iter().find(|e| e.name == name)
    }

    pub fn command(&self, name: &str) -> Option<&CommandDecl> {
        self.commands.iter().find(|c| c.name == name)
    }

    pub fn section_of(&self, entry: &Entry) -> &Section {
        &self.sections[entry.section]
    }

    /// What calling `entry` ends in: its own `how`, or that of the entry point it forwards to.
    pub fn final_how<'a>(&'a self, entry: &'a Entry) -> &'a How {
        match &entry.how {
            How::Forward { target, .. } => self.entry(target).map_or(&entry.how, |t| &t.how),
            how => how,
        }
    }

    /// Whether calling `entry` ends in a stub (`stub` or `ignored`, itself or where it forwards).
    pub fn is_stub(&self, entry: &Entry) -> bool {
        matches!(self.final_how(entry), How::Stub | How::Ignored)
    }
}

/// Reads a description; `file` names it in error messages.
pub fn parse(file: &str, text: &str) -> Result<Api, String> {
    let mut api = Api::default();
    for (line, text) in logical_lines(text) {
        let at = |message: String| format!("{file}:{line}: {message}");
        let (code, doc) = split_comment(&text);
        if code.is_empty() {
            continue;
        }
        if let Some(inner) = code.strip_prefix('[') {
            api.sections.push(parse_section(inner).map_err(at)?);
        } else if let Some(rest) = code.strip_prefix("command ") {
            api.commands.push(parse_command(rest, doc, line).map_err(at)?);
        } else {
            let section = api.sections.len().checked_sub(1).ok_or_else(|| at("an entry before the first [section]".into()))?;
            api.entries.push(parse_entry(code, doc, section, line).map_err(at)?);
        }
    }
    resolve_aliases(&mut api).map_err(|e| format!("{file}: {e}"))?;
    check(&api).map_err(|e| format!("{file}: {e}"))?;
    Ok(api)
}

/// The file's lines with their numbers, an indented line joined to the one before it.
fn logical_lines(text: &str) -> Vec<(usize, String)> {
    let mut lines: Vec<(usize, String)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let continues = line.starts_with([' ', '\t']) && !line.trim().is_empty() && !line.trim_start().starts_with('#');
        match lines.last_mut() {
            Some((_, previous)) if continues => {
                previous.push(' ');
                previous.push_str(line.trim());
            }
            _ => lines.push((i + 1, line.trim().to_string())),
        }
    }
    lines
}

/// Splits off a `#` comment (Rust expressions in a description never need a `#`).
fn split_comment(line: &str) -> (&str, Option<String>) {
    match line.split_once('#') {
        Some((code, comment)) => {
            let comment = comment.trim();
            (code.trim(), (!comment.is_empty()).then(|| comment.to_string()))
        }
        None => (line.trim(), None),
    }
}

fn parse_section(inner: &str) -> Result<Section, String> {
    let inner = inner.strip_suffix(']').ok_or("a section line ends with ]")?;
    let (kind, name) = inner.split_once(' ').ok_or("a section is [kind NAME]")?;
    let kind = match kind {
        "core" => SectionKind::Core,
        "extension" => SectionKind::Extension,
        "glx" => SectionKind::Glx,
        "glut" => SectionKind::Glut,
        other => return Err(format!("unknown section kind {other:?} (core, extension, glx or glut)")),
    };
    Ok(Section { kind, name: name.trim().to_string() })
}

fn parse_command(rest: &str, doc: Option<String>, line: usize) -> Result<CommandDecl, String> {
    let open = rest.find('{').ok_or("a command is `command Name { fields } => method(args)`")?;
    let name = rest[..open].trim().to_string();
    let close = matching(rest, open)?;
    let fields = split_top_level(&rest[open + 1..close]).into_iter().map(|f| parse_param(&f)).collect::<Result<_, _>>()?;
    let after = rest[close + 1..].trim();
    let body = after.strip_prefix("=>").ok_or("a command's fields are followed by => method(args)")?.trim();
    let (execute, fast) = match body.split_once(" fast ") {
        Some((execute, fast)) => (execute.trim().to_string(), Some(fast.trim().to_string())),
        None => (body.to_string(), None),
    };
    check_identifier(&name)?;
    Ok(CommandDecl { name, fields, execute, fast, doc, line })
}

fn parse_entry(code: &str, doc: Option<String>, section: usize, line: usize) -> Result<Entry, String> {
    let (marked_unsafe, code) = match code.strip_prefix("unsafe ") {
        Some(rest) => (true, rest.trim_start()),
        None => (false, code),
    };
    let (signature, how) = code.split_once(" = ").ok_or("an entry is `glName(args) = what it does`")?;
    let signature = signature.trim();
    let how = how.trim();
    let mut entry = Entry { name: String::new(), params: Vec::new(), ret: None, marked_unsafe, how: How::Stub, section, doc, line };
    match signature.find('(') {
        // `glNameARB = glName`: the same function under another name, signature and all.
        None => {
            check_identifier(signature)?;
            check_identifier(how)?;
            entry.name = signature.to_string();
            entry.how = How::Forward { target: how.to_string(), args: None };
            return Ok(entry);
        }
        Some(open) => {
            entry.name = signature[..open].trim().to_string();
            check_identifier(&entry.name)?;
            let close = matching(signature, open)?;
            entry.params = split_top_level(&signature[open + 1..close]).into_iter().map(|p| parse_param(&p)).collect::<Result<_, _>>()?;
            let rest = signature[close + 1..].trim();
            if let Some(ret) = rest.strip_prefix("->") {
                entry.ret = Some(ret.trim().to_string());
            } else if !rest.is_empty() {
                return Err(format!("unexpected {rest:?} after the parameters"));
            }
        }
    }
    entry.how = parse_how(how)?;
    Ok(entry)
}

fn parse_how(how: &str) -> Result<How, String> {
    match how {
        "stub" => return Ok(How::Stub),
        "ignored" => return Ok(How::Ignored),
        _ => {}
    }
    // `glOther` or `glOther(args)`: forwarding to another entry point (checked to exist later).
    let head_len = how.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(how.len());
    let head = &how[..head_len];
    let tail = how[head_len..].trim_start();
    if head.starts_with("gl") && head.len() > 2 && head.as_bytes()[2].is_ascii_uppercase() {
        if tail.is_empty() {
            return Ok(How::Forward { target: head.to_string(), args: None });
        }
        if tail.starts_with('(') && matching(tail, 0)? == tail.len() - 1 {
            return Ok(How::Forward { target: head.to_string(), args: Some(tail[1..tail.len() - 1].trim().to_string()) });
        }
    }
    // `Command { field: expression, ... }`: recorded.
    if head.starts_with(|c: char| c.is_ascii_uppercase()) && tail.starts_with('{') && matching(tail, 0)? == tail.len() - 1 {
        let mut fields = Vec::new();
        for field in split_top_level(&tail[1..tail.len() - 1]) {
            let (name, value) = match field.split_once(':') {
                Some((name, value)) if !value.starts_with(':') => (name.trim().to_string(), value.trim().to_string()),
                _ => (field.trim().to_string(), field.trim().to_string()),
            };
            check_identifier(&name)?;
            fields.push((name, value));
        }
        return Ok(How::Record { command: head.to_string(), fields });
    }
    Ok(How::Run(how.to_string()))
}

fn parse_param(text: &str) -> Result<Param, String> {
    let (name, ty) = text.split_once(':').ok_or_else(|| format!("a parameter is `name: Type`, not {text:?}"))?;
    let (name, ty) = (name.trim(), ty.trim());
    check_identifier(name)?;
    if ty.is_empty() {
        return Err(format!("parameter {name} has no type"));
    }
    Ok(Param { name: name.to_string(), ty: ty.to_string() })
}

fn check_identifier(name: &str) -> Result<(), String> {
    let ok = name.starts_with(|c: char| c.is_alphabetic() || c == '_') && name.chars().all(|c| c.is_alphanumeric() || c == '_');
    if ok { Ok(()) } else { Err(format!("{name:?} is not a name")) }
}

/// Tracks bracket nesting through Rust text. `<` opens only right after a name or `::`
/// (`Option<`, `read::<3, _>`), so that comparisons such as `a < b` do not count, and `>` closes
/// only an open `<` (so `->`, `=>` and `a > b` do not either).
#[derive(Default)]
struct Nesting {
    open: Vec<char>,
    previous: char,
}

impl Nesting {
    fn step(&mut self, c: char) {
        match c {
            '(' | '[' | '{' => self.open.push(c),
            '<' if self.previous.is_alphanumeric() || self.previous == ':' || self.previous == '_' => self.open.push(c),
            ')' | ']' | '}' => {
                self.open.pop();
            }
            '>' if self.open.last() == Some(&'<') && self.previous != '-' && self.previous != '=' => {
                self.open.pop();
            }
            _ => {}
        }
        self.previous = c;
    }

    fn depth(&self) -> usize {
        self.open.len()
    }
}

/// The index of the bracket closing the one at `open`.
fn matching(text: &str, open: usize) -> Result<usize, String> {
    let mut nesting = Nesting::default();
    for (i, c) in text.char_indices().skip_while(|&(i, _)| i < open) {
        nesting.step(c);
        if nesting.depth() == 0 {
            return Ok(i);
        }
    }
    Err(format!("unbalanced brackets in {text:?}"))
}

/// Splits at the commas outside any brackets; empty pieces are dropped.
fn split_top_level(text: &str) -> Vec<String> {
    let mut pieces = Vec::new();
    let mut nesting = Nesting::default();
    let mut current = String::new();
    for c in text.chars() {
        if c == ',' && nesting.depth() == 0 {
            pieces.push(std::mem::take(&mut current));
        } else {
            current.push(c);
        }
        nesting.step(c);
    }
    pieces.push(current);
    pieces.into_iter().map(|p| p.trim().to_string()).filter(|p| !p.is_empty()).collect()
}

/// Gives each `glNameARB = glName` alias its target's signature.
fn resolve_aliases(api: &mut Api) -> Result<(), String> {
    let signatures: HashMap<String, (Vec<Param>, Option<String>, bool, bool)> = api
        .entries
        .iter()
        .map(|e| (e.name.clone(), (e.params.clone(), e.ret.clone(), e.marked_unsafe, is_bare_alias(e))))
        .collect();
    for entry in api.entries.iter_mut().filter(|e| is_bare_alias(e)) {
        let How::Forward { target, .. } = &entry.how else { continue };
        let (params, ret, marked_unsafe, target_is_alias) =
            signatures.get(target).ok_or_else(|| format!("line {}: {} is an alias of {target}, which is not declared", entry.line, entry.name))?;
        if *target_is_alias {
            return Err(format!("line {}: {target} is itself an alias; name the function it stands for", entry.line));
        }
        entry.params = params.clone();
        entry.ret = ret.clone();
        entry.marked_unsafe = *marked_unsafe;
    }
    Ok(())
}

/// `glNameARB = glName` (no signature of its own). Read before the signature is copied in.
fn is_bare_alias(entry: &Entry) -> bool {
    matches!(entry.how, How::Forward { args: None, .. }) && entry.params.is_empty() && entry.ret.is_none() && !entry.marked_unsafe
}

/// Names are unique, commands exist and get exactly their fields, forwards reach an entry.
fn check(api: &Api) -> Result<(), String> {
    let mut seen = HashMap::new();
    for entry in &api.entries {
        if let Some(first) = seen.insert(entry.name.as_str(), entry.line) {
            return Err(format!("line {}: {} is declared twice (first on line {first})", entry.line, entry.name));
        }
    }
    let mut commands = HashMap::new();
    for command in &api.commands {
        if commands.insert(command.name.as_str(), command).is_some() {
            return Err(format!("line {}: command {} is declared twice", command.line, command.name));
        }
    }
    for entry in &api.entries {
        let at = |message: String| format!("line {}: {}: {message}", entry.line, entry.name);
        match &entry.how {
            How::Record { command, fields } => {
                let decl = commands.get(command.as_str()).ok_or_else(|| at(format!("no command {command} is declared")))?;
                let given: Vec<&str> = fields.iter().map(|(name, _)| name.as_str()).collect();
                let wanted: Vec<&str> = decl.fields.iter().map(|f| f.name.as_str()).collect();
                if given != wanted {
                    return Err(at(format!("{command} takes the fields {wanted:?} in that order, not {given:?}")));
                }
                if decl.fast.is_some() && fields.iter().any(|(_, value)| mentions(value, "ctx")) {
                    return Err(at(format!("{command} has a fast path, whose fields are built before the context is reached")));
                }
            }
            How::Forward { target, .. } => {
                let target_entry = api.entry(target).ok_or_else(|| at(format!("forwards to {target}, which is not declared")))?;
                if matches!(target_entry.how, How::Forward { .. }) {
                    return Err(at(format!("forwards to {target}, which forwards again; name the last one")));
                }
            }
            How::Run(_) | How::Stub | How::Ignored => {}
        }
    }
    Ok(())
}

/// Whether `code` uses the identifier `name`.
pub fn mentions(code: &str, name: &str) -> bool {
    code.match_indices(name).any(|(at, _)| {
        let before = code[..at].chars().next_back();
        let after = code[at + name.len()..].chars().next();
        let is_ident = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
        !is_ident(before) && !is_ident(after)
    })
}
