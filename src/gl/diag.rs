//! Diagnostics on stderr: each message once per process, so a call made every frame does not
//! flood the terminal.

use std::collections::HashSet;
use std::sync::Mutex;

/// Prints `message` on stderr, prefixed "glint: ", the first time it is seen.
pub fn report_once(message: &str) {
    static SEEN: Mutex<Option<HashSet<String>>> = Mutex::new(None);
    let Ok(mut seen) = SEEN.lock() else { return };
    if seen.get_or_insert_with(HashSet::new).insert(message.to_string()) {
        eprintln!("glint: {message}");
    }
}
