//! report.html: the report as one static page, opened from the disk (no server, nothing
//! fetched from elsewhere: styles and the sorting script are inline, and the images are the
//! files beside it).
//!
//! One row a program: its line and command, the verdict, the figures of `glint diff`'s
//! summary line, the time, and the glint, OSMesa and heat-map images (each a link to the
//! full-size file). Failures come first: could not render, then beyond tolerance, then
//! within, each in the list's order. Every column but the images sorts: a click on its head
//! sorts worst first, a second click the other way, and the order is kept in the address
//! (`report.html#sort=max`, `#sort=-line`), so it can be bookmarked or sent.

use super::report::{Part, Report, Row};
use crate::cli::diff::{Figures, Verdict};
use crate::image::diff::{format_percent, format_psnr, OFF_BEYOND_8_COLOUR, OFF_BY_1_COLOUR, OFF_BY_2_TO_8_COLOUR};

/// Rows whose images load at once; further down they load as they scroll into view, so a
/// report of thousands of programs opens quickly.
const EAGER_ROWS: usize = 24;

/// A sortable column.
struct Column {
    key: &'static str,
    title: &'static str,
    /// Whether its worst values are its largest (so the first click sorts descending).
    worst_is_largest: bool,
    text: bool,
}

const COLUMNS: &[Column] = &[
    Column { key: "line", title: "line", worst_is_largest: false, text: false },
    Column { key: "program", title: "program", worst_is_largest: false, text: true },
    Column { key: "status", title: "status", worst_is_largest: false, text: false },
    Column { key: "identical", title: "identical", worst_is_largest: false, text: false },
    Column { key: "within1", title: "within 1", worst_is_largest: false, text: false },
    Column { key: "beyond8", title: "beyond 8", worst_is_largest: true, text: false },
    Column { key: "max", title: "max", worst_is_largest: true, text: false },
    Column { key: "psnr", title: "PSNR", worst_is_largest: false, text: false },
    Column { key: "seconds", title: "time", worst_is_largest: true, text: false },
];

/// Columns of figures, which an error row replaces with its message.
const FIGURE_COLUMNS: usize = 5;

/// The whole page.
pub fn page(report: &Report) -> String {
    let mut rows: Vec<&Row> = report.rows.iter().collect();
    let part_order = |row: &Row| report.parts.iter().position(|p| p.list_digest == row.list_digest);
    rows.sort_by_key(|row| (status_rank(row.status), part_order(row), row.line));
    let summary = &report.summary;
    let title = format!(
        "glint diff: {} programs, {} not within tolerance",
        summary.programs,
        summary.beyond + summary.error
    );
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n",
        escape(&title)
    );
    html += &format!("<h1>{}</h1>\n", escape(&title));
    html += &format!("<p id=\"summary\">{}</p>\n", escape(&summary.line()));
    html += &parts(&report.parts);
    html += &legend();
    html += "<table id=\"rows\">\n<thead><tr>";
    for column in COLUMNS {
        let first = if column.worst_is_largest { "descending" } else { "ascending" };
        html += &format!(
            "<th data-key=\"{}\" data-first=\"{first}\" data-type=\"{}\" aria-sort=\"none\"><button type=\"button\">{}</button></th>",
            column.key,
            if column.text { "text" } else { "number" },
            column.title
        );
    }
    html += "<th>glint</th><th>OSMesa</th><th>heat map</th></tr></thead>\n<tbody>\n";
    for (order, row) in rows.iter().enumerate() {
        html += &table_row(row, order);
    }
    html += &format!("</tbody>\n</table>\n<script>{SCRIPT}</script>\n</body>\n</html>\n");
    html
}

fn status_rank(status: Verdict) -> u8 {
    match status {
        Verdict::Error => 0,
        Verdict::Beyond => 1,
        Verdict::Within => 2,
    }
}

fn status_word(status: Verdict) -> &'static str {
    match status {
        Verdict::Error => "error",
        Verdict::Beyond => "beyond",
        Verdict::Within => "within",
    }
}

fn parts(parts: &[Part]) -> String {
    let mut html = String::from("<ul id=\"parts\">\n");
    for part in parts {
        let shard = part.shard.map(|s| format!(", shard {s}")).unwrap_or_default();
        html += &format!(
            "<li><code>{}</code> ({} programs{shard}): glint vs OSMesa {}, at most {}% of pixels off by more than 1 and {}% by more than 8</li>\n",
            escape(&part.list),
            part.programs_in_list,
            escape(&part.driver),
            part.max_off1_pct,
            part.max_off8_pct
        );
    }
    html + "</ul>\n"
}

fn legend() -> String {
    let swatch = |[r, g, b, _]: [u8; 4], text: &str| {
        format!("<span class=\"swatch\" style=\"background:#{r:02x}{g:02x}{b:02x}\"></span>{text} ")
    };
    format!(
        "<p id=\"legend\">Heat map: unchanged pixels dimmed grey, {}{}{}</p>\n",
        swatch(OFF_BY_1_COLOUR, "off by 1,"),
        swatch(OFF_BY_2_TO_8_COLOUR, "off by 2 to 8,"),
        swatch(OFF_BEYOND_8_COLOUR, "off by more than 8.")
    )
}

fn table_row(row: &Row, order: usize) -> String {
    let status = status_word(row.status);
    let command = row_command(row);
    let keys: String = COLUMNS
        .iter()
        .map(|column| format!(" data-{}=\"{}\"", column.key, escape(&sort_value(row, column, &command))))
        .collect();
    let mut html = format!("<tr id=\"line-{}\" class=\"{status}\" data-order=\"{order}\"{keys}>", row.line);
    html += &format!("<td>{}</td>", row.line);
    html += &format!("<td><code>{}</code>{}</td>", escape(&command), logs(row));
    html += &format!("<td class=\"status\">{status}</td>");
    match (&row.figures, &row.error) {
        (Some(figures), _) => html += &figure_cells(figures),
        (None, error) => {
            let message = error.as_deref().unwrap_or("no figures");
            html += &format!("<td colspan=\"{FIGURE_COLUMNS}\" class=\"message\">{}</td>", escape(message));
        }
    }
    html += &format!("<td>{:.1} s</td>", row.seconds);
    let loading = if order < EAGER_ROWS { "eager" } else { "lazy" };
    for (image, alt) in [(&row.glint_image, "glint"), (&row.reference_image, "OSMesa"), (&row.heat_map, "heat map")] {
        html += &match image {
            Some(path) => format!(
                "<td class=\"image\"><a href=\"{0}\"><img src=\"{0}\" alt=\"{alt}, line {1}\" loading=\"{loading}\"></a></td>",
                url_path(path),
                row.line
            ),
            None => "<td class=\"image none\">none</td>".to_string(),
        };
    }
    html + "</tr>\n"
}

/// The list line, as typed.
fn row_command(row: &Row) -> String {
    let entry = super::list::ListEntry { line: row.line, command: row.command.clone(), input_script: row.input_script.clone() };
    entry.display()
}

fn logs(row: &Row) -> String {
    let links: Vec<String> = ["glint", "osmesa"]
        .iter()
        .flat_map(|side| ["stdout", "stderr"].map(|stream| (side, stream)))
        .map(|(side, stream)| format!("<a href=\"{}/{side}.{stream}\">{side} {stream}</a>", url_path(&row.dir)))
        .collect();
    format!("<div class=\"logs\">{}</div>", links.join(" · "))
}

fn figure_cells(f: &Figures) -> String {
    let psnr = format_psnr(f.psnr_db.unwrap_or(f64::INFINITY));
    [
        format!("{}%", format_percent(f.identical, f.pixels)),
        format!("{}%", format_percent(f.identical + f.off_by_1, f.pixels)),
        format!("{}%", format_percent(f.off_beyond_8, f.pixels)),
        f.max_difference.to_string(),
        psnr,
    ]
    .iter()
    .map(|cell| format!("<td class=\"figure\">{}</td>", escape(cell)))
    .collect()
}

/// What the column sorts `row` by. A row without figures sorts as the worst there is.
fn sort_value(row: &Row, column: &Column, command: &str) -> String {
    let worst = if column.worst_is_largest { 1e12 } else { -1.0 };
    let figure = |value: fn(&Figures) -> f64| row.figures.as_ref().map_or(worst, value);
    let number = match column.key {
        "line" => row.line as f64,
        "program" => return command.to_string(),
        "status" => f64::from(status_rank(row.status)),
        "identical" => figure(|f| f.identical_pct),
        "within1" => figure(|f| f.within1_pct),
        "beyond8" => figure(|f| f.beyond8_pct),
        "max" => figure(|f| f64::from(f.max_difference)),
        // Identical frames have no PSNR (infinite): above every finite one.
        "psnr" => figure(|f| f.psnr_db.unwrap_or(1e9)),
        "seconds" => row.seconds,
        _ => worst,
    };
    format!("{number}")
}

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A relative path as a URL path: every byte but unreserved ones and `/` percent-encoded,
/// so that names with spaces, `#` or `?` still link to their file.
fn url_path(path: &str) -> String {
    path.bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => (b as char).to_string(),
            _ => format!("%{b:02X}"),
        })
        .collect()
}

const STYLE: &str = "
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; background: #fff; }
h1 { font-size: 1.4em; margin: 0 0 .3em; }
#parts { margin: .3em 0; padding-left: 1.2em; }
.swatch { display: inline-block; width: .9em; height: .9em; margin: 0 .25em 0 .5em; vertical-align: -.1em; border: 1px solid #0003; }
table { border-collapse: collapse; margin-top: 1em; }
th, td { border-bottom: 1px solid #ddd; padding: .3em .5em; text-align: left; vertical-align: top; }
th { position: sticky; top: 0; background: #f4f4f4; z-index: 1; }
th button { font: inherit; font-weight: 600; border: 0; background: none; cursor: pointer; padding: 0; }
th[aria-sort=ascending] button::after { content: ' \\25B2'; }
th[aria-sort=descending] button::after { content: ' \\25BC'; }
td.figure { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.message { white-space: pre-wrap; max-width: 36em; color: #8a1010; }
tr.error td.status { color: #b00; font-weight: 700; }
tr.beyond td.status { color: #b35c00; font-weight: 700; }
tr.within td.status { color: #1a7f37; }
tr.error { background: #fff0f0; }
tr.beyond { background: #fff8e6; }
.logs { font-size: .85em; margin-top: .3em; }
.logs a { color: #555; }
td.image img { display: block; max-width: 160px; max-height: 160px; }
td.none { color: #999; }
";

const SCRIPT: &str = "
(function () {
  var body = document.querySelector('#rows tbody');
  var heads = Array.prototype.slice.call(document.querySelectorAll('#rows th[data-key]'));
  function sortBy(spec) {
    var reverse = spec.charAt(0) === '-';
    var key = reverse ? spec.slice(1) : spec;
    var head = heads.filter(function (h) { return h.dataset.key === key; })[0];
    if (!head) { key = 'order'; reverse = false; }
    var text = head && head.dataset.type === 'text';
    var descending = head ? (head.dataset.first === 'descending') !== reverse : false;
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = a.dataset[key], y = b.dataset[key];
      var c = text ? x.localeCompare(y) : parseFloat(x) - parseFloat(y);
      if (descending) { c = -c; }
      return c || parseFloat(a.dataset.order) - parseFloat(b.dataset.order);
    });
    rows.forEach(function (r) { body.appendChild(r); });
    heads.forEach(function (h) {
      h.setAttribute('aria-sort', h === head ? (descending ? 'descending' : 'ascending') : 'none');
    });
  }
  function fromAddress() {
    var match = /^#sort=(-?[a-z0-9]+)$/.exec(location.hash);
    sortBy(match ? match[1] : 'order');
  }
  heads.forEach(function (h) {
    h.querySelector('button').addEventListener('click', function () {
      var key = h.dataset.key;
      location.hash = 'sort=' + (location.hash === '#sort=' + key ? '-' + key : key);
    });
  });
  window.addEventListener('hashchange', fromAddress);
  fromAddress();
})();
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_and_paths_are_escaped() {
        assert_eq!(escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
        assert_eq!(url_path("../shard 1/0007-a#b/glint.png"), "../shard%201/0007-a%23b/glint.png");
    }
}
