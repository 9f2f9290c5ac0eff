//! The input script of a headless run (`glint run --input FILE`, GLINT_INPUT=FILE, or
//! `--keys STRING`, GLINT_KEYS): one event a line, each delivered before the frame it names,
//! so that the same script gives the same frames on every run.
//!
//! ```text
//! # a comment; blank lines are skipped
//! 2 key a              # before frame 2 (frame 1 is the first picture)
//! 2 key-up a           # a line without a frame number goes with the frame before it
//! 3 special LEFT       # GLUT_KEY_LEFT, by its GLUT name (F1..F12, PAGE_UP, HOME, ...)
//! 3 key ctrl+c         # modifiers: shift+, ctrl+, alt+ (ctrl+letter is the control code)
//! 4 mouse down left 10 20
//! 4 motion 30 40       # glutMotionFunc while a button is held, passive motion otherwise
//! 4 mouse up left 30 40
//! 5 click right 5 5    # down and up
//! 5 wheel up 50 50     # buttons 3 (up) and 4 (down), or glutMouseWheelFunc
//! 6 menu right 2       # the entry with value 2 of the menu on the right button
//! 7 reshape 400 300
//! 8 enter 10 10 / leave / close / window 2 (later lines go to top-level window 2)
//! ```

use super::enums::*;
use super::events::{Event, InputEvent};
use std::os::raw::c_int;

/// The largest window a script may ask for, so that a typo cannot allocate gigabytes.
pub const MAX_RESHAPE: c_int = 16384;

/// One line of the script, ready to deliver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScriptEvent {
    /// The frame it is delivered before (1: before the first display).
    pub frame: u32,
    /// Its line in the script, for messages.
    pub line: usize,
    pub event: InputEvent,
}

/// A parsed script: its events in delivery order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Script {
    pub events: std::collections::VecDeque<ScriptEvent>,
}

impl Script {
    /// The frame of the last event: a run given a script and no frame count goes as far as that.
    pub fn last_frame(&self) -> u32 {
        self.events.iter().map(|e| e.frame).max().unwrap_or(1)
    }

    /// Takes the events to deliver before frame `frame`, in order.
    pub fn take_due(&mut self, frame: u32) -> Vec<ScriptEvent> {
        let mut due = Vec::new();
        while self.events.front().is_some_and(|e| e.frame <= frame) {
            due.extend(self.events.pop_front());
        }
        due
    }

    /// Takes the events of the earliest frame still waiting (when the program waits for input).
    pub fn take_next_frame(&mut self) -> Vec<ScriptEvent> {
        match self.events.front() {
            Some(first) => {
                let frame = first.frame;
                self.take_due(frame)
            }
            None => Vec::new(),
        }
    }
}

/// Reads a script; the error names the line.
pub fn parse(text: &str) -> Result<Script, String> {
    let mut script = Script::default();
    let mut frame = 1;
    let mut window = 1;
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let words: Vec<&str> = raw.split('#').next().unwrap_or("").split_whitespace().collect();
        if words.is_empty() {
            continue;
        }
        let at_line = |e: String| format!("line {line}: {e} (in {raw:?})");
        let (tagged, rest) = match words[0].parse::<u32>() {
            Ok(n) => (Some(n), &words[1..]),
            Err(_) => (None, &words[..]),
        };
        if let Some(n) = tagged {
            if n == 0 {
                return Err(at_line("frames count from 1".into()));
            }
            if n < frame {
                return Err(at_line(format!("frame {n} comes after frame {frame}: lines go in frame order")));
            }
            frame = n;
        }
        if rest.first() == Some(&"window") {
            window = match rest {
                [_, id] => id.parse().ok().filter(|&id: &c_int| id > 0).ok_or_else(|| at_line(format!("{id} is not a window number")))?,
                _ => return Err(at_line("window wants one window number".into())),
            };
            continue;
        }
        for (position, modifiers, event) in parse_event(rest).map_err(at_line)? {
            script.events.push_back(ScriptEvent { frame, line, event: InputEvent { window, position, modifiers, event } });
        }
    }
    Ok(script)
}

/// `--keys STRING`: one key (down and up) before each frame from the second on.
pub fn from_keys(keys: &str) -> Script {
    let mut script = Script::default();
    for (i, code) in keys.bytes().enumerate() {
        let frame = i as u32 + 2;
        for down in [true, false] {
            let event = Event::Key { code, down, repeat: false };
            script.events.push_back(ScriptEvent { frame, line: 0, event: InputEvent { window: 1, position: None, modifiers: 0, event } });
        }
    }
    script
}

type Parsed = Vec<(Option<(c_int, c_int)>, c_int, Event)>;

fn parse_event(words: &[&str]) -> Result<Parsed, String> {
    let Some((&verb, args)) = words.split_first() else { return Err("a frame number but no event".into()) };
    let one = |position, modifiers, event| Ok(vec![(position, modifiers, event)]);
    match verb {
        "key" | "key-up" => {
            let (name, repeat) = key_arguments(verb, args)?;
            let (modifiers, code) = parse_key(name)?;
            one(None, modifiers, Event::Key { code, down: verb == "key", repeat })
        }
        "special" | "special-up" => {
            let (name, repeat) = key_arguments(verb, args)?;
            let (modifiers, name) = split_modifiers(name)?;
            let key = special_key(name).ok_or_else(|| format!("{name} is not a GLUT special key (LEFT, F1, PAGE_UP, ...)"))?;
            one(None, modifiers, Event::Special { key, down: verb == "special", repeat })
        }
        "mouse" => {
            let [state, button, x, y] = args else { return Err("mouse wants down|up BUTTON X Y".into()) };
            let down = match *state {
                "down" => true,
                "up" => false,
                other => return Err(format!("mouse {other}: the state is down or up")),
            };
            let (modifiers, button) = parse_button(button)?;
            one(Some(point(x, y)?), modifiers, Event::Button { button, down })
        }
        "click" => {
            let [button, x, y] = args else { return Err("click wants BUTTON X Y".into()) };
            let (modifiers, button) = parse_button(button)?;
            let at = Some(point(x, y)?);
            Ok([true, false].map(|down| (at, modifiers, Event::Button { button, down })).to_vec())
        }
        "wheel" => {
            let [direction, x, y] = args else { return Err("wheel wants up|down X Y".into()) };
            let (modifiers, direction) = split_modifiers(direction)?;
            let direction = match direction {
                "up" => 1,
                "down" => -1,
                other => return Err(format!("wheel {other}: the direction is up or down")),
            };
            one(Some(point(x, y)?), modifiers, Event::Wheel { direction })
        }
        "motion" => {
            let [x, y] = args else { return Err("motion wants X Y".into()) };
            one(Some(point(x, y)?), 0, Event::Motion)
        }
        "enter" => {
            let [x, y] = args else { return Err("enter wants X Y".into()) };
            one(Some(point(x, y)?), 0, Event::Entry { entered: true })
        }
        "leave" => no_arguments(verb, args).and_then(|()| one(None, 0, Event::Entry { entered: false })),
        "close" => no_arguments(verb, args).and_then(|()| one(None, 0, Event::Close)),
        "menu" => {
            let (button, value, at) = match args {
                [button, value] => (button, value, None),
                [button, value, x, y] => (button, value, Some(point(x, y)?)),
                _ => return Err("menu wants BUTTON VALUE, optionally X Y".into()),
            };
            let (_, button) = parse_button(button)?;
            let value = value.parse().map_err(|_| format!("{value} is not a menu entry's value"))?;
            one(at, 0, Event::MenuChoice { button, value })
        }
        "reshape" => {
            let [w, h] = args else { return Err("reshape wants WIDTH HEIGHT".into()) };
            let size = |s: &str| s.parse::<c_int>().ok().filter(|v| (1..=MAX_RESHAPE).contains(v));
            match (size(w), size(h)) {
                (Some(width), Some(height)) => one(None, 0, Event::Reshape { width, height }),
                _ => Err(format!("reshape {w} {h}: sizes go from 1 to {MAX_RESHAPE}")),
            }
        }
        other => Err(format!(
            "unknown event {other:?} (key, key-up, special, special-up, mouse, click, wheel, motion, enter, leave, menu, reshape, close, window)"
        )),
    }
}

fn no_arguments(verb: &str, args: &[&str]) -> Result<(), String> {
    if args.is_empty() {
        Ok(())
    } else {
        Err(format!("{verb} takes nothing after it"))
    }
}

/// A key's name and whether the line ends in `repeat` (a key held down, repeating).
fn key_arguments<'a>(verb: &str, args: &[&'a str]) -> Result<(&'a str, bool), String> {
    match args {
        [name] => Ok((name, false)),
        [name, "repeat"] => Ok((name, true)),
        _ => Err(format!("{verb} wants one key, optionally followed by `repeat`")),
    }
}

fn point(x: &str, y: &str) -> Result<(c_int, c_int), String> {
    let coordinate = |s: &str| s.parse::<c_int>().map_err(|_| format!("{s} is not a whole number of pixels"));
    Ok((coordinate(x)?, coordinate(y)?))
}

/// Takes the `shift+`, `ctrl+` and `alt+` prefixes off `word`.
fn split_modifiers(word: &str) -> Result<(c_int, &str), String> {
    let mut modifiers = 0;
    let mut rest = word;
    while let Some((prefix, tail)) = rest.split_once('+').filter(|(_, tail)| !tail.is_empty()) {
        modifiers |= match prefix.to_ascii_lowercase().as_str() {
            "shift" => GLUT_ACTIVE_SHIFT,
            "ctrl" | "control" => GLUT_ACTIVE_CTRL,
            "alt" => GLUT_ACTIVE_ALT,
            _ => return Err(format!("{prefix}+ is not a modifier (shift+, ctrl+, alt+)")),
        };
        rest = tail;
    }
    Ok((modifiers, rest))
}

/// A key with a character: one character as typed, or a name (space, escape, enter, tab,
/// backspace, delete). With ctrl, a letter gives its control code, as X11 reports it.
fn parse_key(word: &str) -> Result<(c_int, u8), String> {
    let (modifiers, name) = split_modifiers(word)?;
    let code = match name.to_ascii_lowercase().as_str() {
        _ if name.len() == 1 => name.as_bytes()[0],
        "space" => b' ',
        "escape" | "esc" => 27,
        "enter" | "return" => b'\r',
        "tab" => b'\t',
        "backspace" => 8,
        "delete" | "del" => 127,
        _ => return Err(format!("{name} is not a key: one character, or space, escape, enter, tab, backspace, delete")),
    };
    let code = if modifiers & GLUT_ACTIVE_CTRL != 0 && code.is_ascii_alphabetic() { code.to_ascii_lowercase() - b'a' + 1 } else { code };
    if !code.is_ascii() {
        return Err(format!("{name} is not an ASCII key"));
    }
    Ok((modifiers, code))
}

/// A mouse button: left, middle, right, or its number (0 to 4; 3 and 4 are the wheel's).
fn parse_button(word: &str) -> Result<(c_int, c_int), String> {
    let (modifiers, name) = split_modifiers(word)?;
    let button = match name {
        "left" => GLUT_LEFT_BUTTON,
        "middle" => GLUT_MIDDLE_BUTTON,
        "right" => GLUT_RIGHT_BUTTON,
        _ => name.parse().ok().filter(|b| (0..=4).contains(b)).ok_or_else(|| format!("{name} is not a mouse button (left, middle, right, 0-4)"))?,
    };
    Ok((modifiers, button))
}

/// GLUT_KEY_* by its name, with or without the GLUT_KEY_ prefix, in any case.
pub fn special_key(name: &str) -> Option<c_int> {
    let upper = name.to_ascii_uppercase();
    let name = upper.strip_prefix("GLUT_KEY_").unwrap_or(&upper);
    if let Some(n) = name.strip_prefix('F').and_then(|n| n.parse::<c_int>().ok()).filter(|n| (1..=12).contains(n)) {
        return Some(GLUT_KEY_F1 + n - 1);
    }
    const NAMED: [(&str, c_int); 20] = [
        ("LEFT", GLUT_KEY_LEFT),
        ("UP", GLUT_KEY_UP),
        ("RIGHT", GLUT_KEY_RIGHT),
        ("DOWN", GLUT_KEY_DOWN),
        ("PAGE_UP", GLUT_KEY_PAGE_UP),
        ("PAGE_DOWN", GLUT_KEY_PAGE_DOWN),
        ("HOME", GLUT_KEY_HOME),
        ("END", GLUT_KEY_END),
        ("INSERT", GLUT_KEY_INSERT),
        ("NUM_LOCK", GLUT_KEY_NUM_LOCK),
        ("BEGIN", GLUT_KEY_BEGIN),
        ("DELETE", GLUT_KEY_DELETE),
        ("SHIFT_L", GLUT_KEY_SHIFT_L),
        ("SHIFT_R", GLUT_KEY_SHIFT_R),
        ("CTRL_L", GLUT_KEY_CTRL_L),
        ("CTRL_R", GLUT_KEY_CTRL_R),
        ("ALT_L", GLUT_KEY_ALT_L),
        ("ALT_R", GLUT_KEY_ALT_R),
        ("SUPER_L", GLUT_KEY_SUPER_L),
        ("SUPER_R", GLUT_KEY_SUPER_R),
    ];
    NAMED.iter().find(|(n, _)| *n == name).map(|&(_, key)| key)
}

/// The script a run was given: GLINT_INPUT (a file) or GLINT_KEYS (a string); None without
/// either. The error says what is wrong, naming the file and line.
pub fn from_env() -> Result<Option<Script>, String> {
    if let Some(path) = std::env::var_os("GLINT_INPUT").filter(|p| !p.is_empty()) {
        return read_file(std::path::Path::new(&path)).map(Some);
    }
    Ok(std::env::var("GLINT_KEYS").ok().filter(|k| !k.is_empty()).map(|keys| from_keys(&keys)))
}

/// Reads and parses the script in `path`.
pub fn read_file(path: &std::path::Path) -> Result<Script, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read the input script {}: {e}", path.display()))?;
    parse(&text).map_err(|e| format!("input script {}, {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn events(text: &str) -> Vec<(u32, Event, c_int, Option<(c_int, c_int)>)> {
        let script = parse(text).unwrap_or_else(|e| panic!("{e}"));
        script.events.iter().map(|e| (e.frame, e.event.event, e.event.modifiers, e.event.position)).collect()
    }

    #[test]
    fn keys_special_keys_and_modifiers() {
        let got = events("2 key a\nkey-up a\n3 special LEFT\n3 special-up glut_key_f5\n4 key ctrl+c\n4 key shift+A repeat\n5 key escape\n");
        assert_eq!(
            got,
            vec![
                (2, Event::Key { code: b'a', down: true, repeat: false }, 0, None),
                (2, Event::Key { code: b'a', down: false, repeat: false }, 0, None),
                (3, Event::Special { key: GLUT_KEY_LEFT, down: true, repeat: false }, 0, None),
                (3, Event::Special { key: GLUT_KEY_F5, down: false, repeat: false }, 0, None),
                (4, Event::Key { code: 3, down: true, repeat: false }, GLUT_ACTIVE_CTRL, None),
                (4, Event::Key { code: b'A', down: true, repeat: true }, GLUT_ACTIVE_SHIFT, None),
                (5, Event::Key { code: 27, down: true, repeat: false }, 0, None),
            ]
        );
    }

    #[test]
    fn mouse_wheel_motion_and_menus() {
        let got = events("mouse down ctrl+left 10 20\nmotion 30 -4\nclick right 1 2\nwheel down 5 6\nmenu right 7\nmenu middle 2 8 9\n");
        let at = |x, y| Some((x, y));
        assert_eq!(
            got,
            vec![
                (1, Event::Button { button: 0, down: true }, GLUT_ACTIVE_CTRL, at(10, 20)),
                (1, Event::Motion, 0, at(30, -4)),
                (1, Event::Button { button: 2, down: true }, 0, at(1, 2)),
                (1, Event::Button { button: 2, down: false }, 0, at(1, 2)),
                (1, Event::Wheel { direction: -1 }, 0, at(5, 6)),
                (1, Event::MenuChoice { button: 2, value: 7 }, 0, None),
                (1, Event::MenuChoice { button: 1, value: 2 }, 0, at(8, 9)),
            ]
        );
    }

    #[test]
    fn window_lines_address_later_events() {
        let script = parse("key a\n2 window 3\nkey b\n").unwrap();
        let windows: Vec<c_int> = script.events.iter().map(|e| e.event.window).collect();
        assert_eq!(windows, vec![1, 3]);
        assert_eq!(script.last_frame(), 2);
    }

    #[test]
    fn bad_lines_are_named() {
        for (text, wanted) in [
            ("key a\n\n3 jump\n", "line 3: unknown event \"jump\""),
            ("special LEFTISH", "line 1: LEFTISH is not a GLUT special key"),
            ("3 key a\n2 key b", "line 2: frame 2 comes after frame 3"),
            ("0 key a", "line 1: frames count from 1"),
            ("mouse down left 10", "line 1: mouse wants down|up BUTTON X Y"),
            ("mouse down thumb 1 1", "line 1: thumb is not a mouse button"),
            ("reshape 100000 10", "line 1: reshape 100000 10: sizes go from 1 to 16384"),
            ("key meta+a", "line 1: meta+ is not a modifier"),
            ("key abc", "line 1: abc is not a key"),
            ("motion 1 x", "line 1: x is not a whole number of pixels"),
            ("7", "line 1: a frame number but no event"),
            ("window 0", "line 1: 0 is not a window number"),
        ] {
            let error = parse(text).unwrap_err();
            assert!(error.starts_with(wanted), "{text:?}: {error}");
        }
    }

    #[test]
    fn comments_and_plus_as_a_key() {
        assert_eq!(events("# nothing\n  \n2 key + # the plus key\n")[0].1, Event::Key { code: b'+', down: true, repeat: false });
    }

    #[test]
    fn keys_shorthand_types_one_key_a_frame() {
        let script = from_keys("ab");
        let frames: Vec<u32> = script.events.iter().map(|e| e.frame).collect();
        assert_eq!(frames, vec![2, 2, 3, 3]);
        assert_eq!(script.last_frame(), 3);
    }

    #[test]
    fn events_are_taken_by_frame() {
        let mut script = parse("2 key a\n4 key b\nkey c\n").unwrap();
        assert!(script.take_due(1).is_empty());
        assert_eq!(script.take_due(3).len(), 1);
        assert_eq!(script.take_next_frame().len(), 2);
        assert!(script.events.is_empty());
    }
}
