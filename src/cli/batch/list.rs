//! The list of a batch diff: one program a line, with its arguments and an optional input
//! script.
//!
//! ```text
//! # The Red Book's lighting chapter; blank lines and lines starting with # are skipped.
//! ./light
//! ./movelight --slow            # a comment may end a line too
//! students/ada/spin 'two words' < keys.txt
//! ```
//!
//! A line is split into words at blanks as a shell would: `'...'` keeps everything literally,
//! `"..."` keeps everything but `\"` and `\\`, and `\` outside quotes keeps the next character.
//! An unquoted word starting with `#` starts a comment. The first word is the program, the
//! others its arguments; an unquoted `< FILE` (or `<FILE`) at the end names the input script,
//! passed to both runs as `glint run --input FILE`. Nothing is expanded (no variables, globs,
//! `~`), and the shell's other operators (`|`, `>`, `;`, `&`, `$`, a backquote) are refused
//! unquoted, so a line that means something else in a shell is an error rather than a surprise.
//! Every program runs in the list's directory, so relative paths on a line (the program, its
//! file arguments, the input script) are relative to the list.

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// One program of the list.
#[derive(Clone, Debug, PartialEq)]
pub struct ListEntry {
    /// The line it is on, counting from 1.
    pub line: usize,
    /// The program and its arguments.
    pub command: Vec<String>,
    /// The input script after `<`.
    pub input_script: Option<String>,
}

impl ListEntry {
    /// The directory of this entry's files in the batch's output: the line number (which no
    /// other entry of the list has) and the program's name, e.g. `0007-movelight`.
    pub fn dir_name(&self) -> String {
        let program = self.command.first().map(String::as_str).unwrap_or("");
        let name = Path::new(program).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let safe: String = name
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') { c } else { '_' })
            .take(40)
            .collect();
        format!("{:04}-{}", self.line, safe.trim_start_matches('.'))
    }

    /// The line as a person reads it: the words, quoted where they need it.
    pub fn display(&self) -> String {
        let mut text = self.command.iter().map(|word| quoted(word)).collect::<Vec<_>>().join(" ");
        if let Some(script) = &self.input_script {
            text += &format!(" < {}", quoted(script));
        }
        text
    }
}

/// A word as it would be written on a line of the list.
fn quoted(word: &str) -> String {
    let plain = !word.is_empty() && word.chars().all(|c| c.is_ascii_alphanumeric() || "+-./_=:,@%^".contains(c));
    if plain {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r#"'"'"'"#))
    }
}

/// One part of a list split N ways: `--shard K/N`, K counting from 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;

    fn from_str(text: &str) -> Result<Shard, String> {
        let parsed = text.split_once('/').and_then(|(k, n)| Some((k.parse::<usize>().ok()?, n.parse::<usize>().ok()?)));
        match parsed {
            Some((index, count)) if (1..=count).contains(&index) => Ok(Shard { index, count }),
            _ => Err(format!("--shard {text}: give K/N with 1 <= K <= N, e.g. 3/8")),
        }
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl Shard {
    /// Whether the entry at `position` (counting the list's programs from 0) is this shard's.
    /// Dealt round-robin rather than cut into blocks, so that a list sorted by anything
    /// (student, difficulty, size) spreads evenly over the shards.
    pub fn takes(&self, position: usize) -> bool {
        position % self.count == self.index - 1
    }
}

/// A list as read from its file.
#[derive(Clone, Debug)]
pub struct CommandList {
    /// The file, as given.
    pub path: PathBuf,
    /// Names the list's content, so that a merge can tell the shards of one list from another
    /// list's, whatever path each machine read it by.
    pub digest: String,
    pub entries: Vec<ListEntry>,
}

impl CommandList {
    pub fn read(path: &Path) -> Result<CommandList, String> {
        let bytes = std::fs::read(path).map_err(|e| format!("cannot read the list {}: {e}", path.display()))?;
        let text = String::from_utf8(bytes.clone()).map_err(|e| {
            let line = 1 + bytes[..e.utf8_error().valid_up_to()].iter().filter(|&&b| b == b'\n').count();
            format!("{}:{line}: not UTF-8 text", path.display())
        })?;
        let entries = parse_list(&text).map_err(|errors| {
            errors.iter().map(|(line, error)| format!("{}:{line}: {error}", path.display())).collect::<Vec<_>>().join("\n")
        })?;
        if entries.is_empty() {
            return Err(format!("{} lists no program (every line is blank or a comment)", path.display()));
        }
        Ok(CommandList { path: path.to_path_buf(), digest: digest(&bytes), entries })
    }

    /// The entries `shard` runs (all of them without one), in the list's order.
    pub fn shard(&self, shard: Option<Shard>) -> Vec<&ListEntry> {
        let taken = |position: &usize| shard.is_none_or(|s| s.takes(*position));
        self.entries.iter().enumerate().filter(|(position, _)| taken(position)).map(|(_, entry)| entry).collect()
    }

    /// The directory the programs run in: the list's own.
    pub fn dir(&self) -> Result<PathBuf, String> {
        let dir = self.path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        std::path::absolute(dir).map_err(|e| format!("cannot find the directory of {}: {e}", self.path.display()))
    }
}

/// FNV-1a over the bytes: an identity for a file's content, not a defence against forgery.
fn digest(bytes: &[u8]) -> String {
    let hash = bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |hash, &b| (hash ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3));
    format!("{hash:016x}")
}

/// Every entry of a list, or every line that is wrong with what is wrong with it.
pub fn parse_list(text: &str) -> Result<Vec<ListEntry>, Vec<(usize, String)>> {
    let mut entries = Vec::new();
    let mut errors = Vec::new();
    for (index, line) in text.lines().enumerate() {
        match parse_line(line) {
            Ok(Some((command, input_script))) => entries.push(ListEntry { line: index + 1, command, input_script }),
            Ok(None) => {}
            Err(error) => errors.push((index + 1, error)),
        }
    }
    if errors.is_empty() {
        Ok(entries)
    } else {
        Err(errors)
    }
}

/// A piece of a line.
#[derive(Debug, PartialEq)]
enum Token {
    Word(String),
    /// An unquoted `<`.
    Input,
}

/// The program with its arguments and input script, or None for a blank or comment line.
fn parse_line(line: &str) -> Result<Option<(Vec<String>, Option<String>)>, String> {
    let tokens = tokens(line)?;
    let split = tokens.iter().position(|t| *t == Token::Input);
    let (command, after) = match split {
        Some(at) => (&tokens[..at], Some(&tokens[at + 1..])),
        None => (&tokens[..], None),
    };
    let words = |tokens: &[Token]| -> Vec<String> {
        tokens.iter().filter_map(|t| if let Token::Word(w) = t { Some(w.clone()) } else { None }).collect()
    };
    let command = words(command);
    let input_script = match after {
        None => None,
        Some([Token::Word(script)]) => Some(script.clone()),
        Some([]) => return Err("`<` needs the input script's file after it".to_string()),
        Some(more) if more.contains(&Token::Input) => return Err("one `< INPUT` a line".to_string()),
        Some(_) => return Err("only the input script may follow `<` (the program's arguments go before it)".to_string()),
    };
    match (command.is_empty(), &input_script) {
        (true, None) => Ok(None),
        (true, Some(_)) => Err("no program before `<`".to_string()),
        (false, _) => Ok(Some((command, input_script))),
    }
}

/// Splits a line into words and `<`s (quoting in the module documentation).
fn tokens(line: &str) -> Result<Vec<Token>, String> {
    let mut tokens = Vec::new();
    let mut word: Option<String> = None;
    let mut chars = line.chars();
    while let Some(c) = chars.next() {
        match c {
            ' ' | '\t' | '\r' => tokens.extend(word.take().map(Token::Word)),
            '#' if word.is_none() => break,
            '<' => {
                tokens.extend(word.take().map(Token::Word));
                tokens.push(Token::Input);
            }
            '\'' => word.get_or_insert_with(String::new).push_str(&quoted_until(&mut chars, '\'')?),
            '"' => word.get_or_insert_with(String::new).push_str(&quoted_until(&mut chars, '"')?),
            '\\' => match chars.next() {
                Some(next) => word.get_or_insert_with(String::new).push(next),
                None => return Err("the line ends in `\\` (a list entry is one line)".to_string()),
            },
            '|' | '>' | ';' | '&' | '$' | '`' => {
                return Err(format!(
                    "unquoted `{c}`: a list line is a program and its arguments, not shell (quote it to pass it to the program)"
                ))
            }
            c => word.get_or_insert_with(String::new).push(c),
        }
    }
    tokens.extend(word.take().map(Token::Word));
    Ok(tokens)
}

/// The rest of a quoted piece, after its opening `quote`, up to the closing one.
fn quoted_until(chars: &mut std::str::Chars, quote: char) -> Result<String, String> {
    let mut text = String::new();
    while let Some(c) = chars.next() {
        match c {
            c if c == quote => return Ok(text),
            '\\' if quote == '"' => match chars.next() {
                Some(escaped @ ('"' | '\\')) => text.push(escaped),
                Some(other) => {
                    text.push('\\');
                    text.push(other);
                }
                None => break,
            },
            c => text.push(c),
        }
    }
    Err(format!("unterminated {quote}quote"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    fn entry(line: usize, command: &[&str], input_script: Option<&str>) -> ListEntry {
        ListEntry { line, command: words(command), input_script: input_script.map(str::to_string) }
    }

    #[test]
    fn programs_arguments_and_input_scripts() {
        let text = "# a comment\n\n./light\n  ./spin -n 3 # trailing comment\nsub/prog 'two words' \"a \\\"b\\\"\" c\\ d < keys.txt\n\
                    ./p <keys.txt\n./q 'x#y' a#b '<' \"|\"\n";
        let entries = parse_list(text).unwrap();
        assert_eq!(
            entries,
            vec![
                entry(3, &["./light"], None),
                entry(4, &["./spin", "-n", "3"], None),
                entry(5, &["sub/prog", "two words", "a \"b\"", "c d"], Some("keys.txt")),
                entry(6, &["./p"], Some("keys.txt")),
                entry(7, &["./q", "x#y", "a#b", "<", "|"], None),
            ]
        );
    }

    #[test]
    fn errors_name_every_bad_line() {
        let text = "./ok\n./a 'open\n./b <\n< keys.txt\n./c < a b\n./d | tee\n./e > out\n./f $HOME\n./g < a < b\n./h \\";
        let errors = parse_list(text).unwrap_err();
        let lines: Vec<usize> = errors.iter().map(|(line, _)| *line).collect();
        assert_eq!(lines, vec![2, 3, 4, 5, 6, 7, 8, 9, 10], "{errors:?}");
        let message = |line: usize| errors.iter().find(|(l, _)| *l == line).map(|(_, m)| m.as_str()).unwrap();
        assert_eq!(message(2), "unterminated 'quote");
        assert!(message(3).contains("needs the input script"), "{}", message(3));
        assert!(message(4).contains("no program"), "{}", message(4));
        assert!(message(5).contains("arguments go before it"), "{}", message(5));
        assert!(message(6).starts_with("unquoted `|`"), "{}", message(6));
        assert!(message(9).contains("one `< INPUT`"), "{}", message(9));
    }

    #[test]
    fn read_names_the_file_and_line() {
        let dir = std::env::temp_dir().join(format!("glint-list-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("list.txt");
        std::fs::write(&path, "./a\n./b 'x\n").unwrap();
        let error = CommandList::read(&path).unwrap_err();
        assert_eq!(error, format!("{}:2: unterminated 'quote", path.display()));
        std::fs::write(&path, b"./a\n./b \xff\n").unwrap();
        assert_eq!(CommandList::read(&path).unwrap_err(), format!("{}:2: not UTF-8 text", path.display()));
        std::fs::write(&path, "# nothing\n\n").unwrap();
        assert!(CommandList::read(&path).unwrap_err().contains("lists no program"));
        std::fs::write(&path, "./a\n").unwrap();
        let list = CommandList::read(&path).unwrap();
        assert_eq!(list.dir().unwrap(), dir);
        std::fs::write(&path, "./b\n").unwrap();
        assert_ne!(CommandList::read(&path).unwrap().digest, list.digest, "the digest follows the content");
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(CommandList::read(&path).unwrap_err().starts_with("cannot read the list"));
    }

    #[test]
    fn shards_deal_the_programs_round_robin() {
        let list = CommandList {
            path: PathBuf::from("l"),
            digest: String::new(),
            entries: (1..=7).map(|line| entry(line * 2, &["./p"], None)).collect(),
        };
        let lines = |shard: Option<Shard>| list.shard(shard).iter().map(|e| e.line).collect::<Vec<_>>();
        assert_eq!(lines(None), vec![2, 4, 6, 8, 10, 12, 14]);
        assert_eq!(lines(Some("1/3".parse().unwrap())), vec![2, 8, 14]);
        assert_eq!(lines(Some("2/3".parse().unwrap())), vec![4, 10]);
        assert_eq!(lines(Some("3/3".parse().unwrap())), vec![6, 12]);
        let mut all: Vec<usize> = (1..=3).flat_map(|k| lines(Some(Shard { index: k, count: 3 }))).collect();
        all.sort();
        assert_eq!(all, lines(None), "the shards cover the list once");
        assert!(lines(Some("9/9".parse().unwrap())).is_empty(), "a shard past the list's end runs nothing");
    }

    #[test]
    fn shard_syntax() {
        assert_eq!("3/8".parse::<Shard>().unwrap(), Shard { index: 3, count: 8 });
        for bad in ["0/4", "5/4", "1/0", "2", "a/b", "1/2/3", "-1/2"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
        assert_eq!(Shard { index: 2, count: 5 }.to_string(), "2/5");
    }

    #[test]
    fn directory_names_and_display() {
        let e = entry(7, &["students/ada lovelace/spin!", "a b", "it's"], Some("my keys.txt"));
        assert_eq!(e.dir_name(), "0007-spin_");
        assert_eq!(e.display(), r#"'students/ada lovelace/spin!' 'a b' 'it'"'"'s' < 'my keys.txt'"#);
        assert_eq!(parse_list(&e.display()).unwrap()[0].command, e.command, "display reads back");
        assert_eq!(entry(12345, &[".hidden"], None).dir_name(), "12345-hidden");
    }
}
