//! A pop-up menu on a display window, drawn by glint over the window's picture (never into the
//! GL framebuffer, so the program's pixels and glReadPixels are untouched), with freeglut's
//! look and behaviour: Helvetica 18 labels on grey, the entry under the pointer on white, a
//! submenu opening to the right of its entry; a click (or the release of a drag) on an entry
//! chooses it, a press outside every open level closes the menu.

use super::super::font_handles::Font;
use super::super::fonts::{bitmap_font, BitmapFont};

/// Pixels of the bevel around a menu, and of the margin of each entry (freeglut's).
const BORDER: i32 = 2;
const LIGHT: u32 = 0xFF_FF_FF;
const DARK: u32 = 0x80_80_80;
/// 0.7 of full intensity, as GL would round it.
const BACKGROUND: u32 = 0xB3_B3_B3;
const TEXT: u32 = 0x00_00_00;

/// What an entry does.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// An entry: choosing it calls its menu's callback with the entry's value.
    Entry,
    /// Opens the menu at this index of [`MenuTree::menus`].
    Submenu(usize),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    pub label: String,
    pub action: Action,
}

/// One menu: GLUT's id (whose callback a choice calls) and its entries.
#[derive(Clone, Debug, PartialEq)]
pub struct Menu {
    pub id: i32,
    pub items: Vec<Item>,
}

/// The menus reachable from the one attached to a button, as they were when it opened (GLUT
/// forbids changing menus while one is in use): the attached one first.
#[derive(Clone, Debug, PartialEq)]
pub struct MenuTree {
    pub menus: Vec<Menu>,
}

/// What a pointer event did to an open menu.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// Still open; `redraw` when its look changed.
    Open { redraw: bool },
    /// Entry `item` (counted from 1, as GLUT counts items) of menu `menu` was chosen: the menu
    /// closes and that menu's callback gets the entry's value.
    Chosen { menu: i32, item: usize },
    /// Closed without a choice.
    Closed,
}

/// One level on screen: a menu of the tree at a place, with the entry under the pointer.
#[derive(Clone, Debug, PartialEq)]
struct Level {
    menu: usize,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    highlighted: Option<usize>,
}

/// A menu open on a window of `area` pixels: its levels, the attached menu first.
pub struct OpenMenu {
    tree: MenuTree,
    levels: Vec<Level>,
    area: (i32, i32),
}

fn font() -> Option<&'static BitmapFont> {
    bitmap_font(Font::BitmapHelvetica18)
}

fn entry_height() -> i32 {
    font().map_or(18, |f| f.line_height) + BORDER
}

fn text_width(text: &str) -> i32 {
    let Some(font) = font() else { return 0 };
    text.bytes().filter_map(|c| font.glyph(c as i32)).map(|g| g.advance as i32).sum()
}

/// A menu's box, as freeglut sizes it: the widest label (and a submenu's arrow) with margins.
fn box_size(menu: &Menu) -> (i32, i32) {
    let arrow = text_width("_");
    let widest = menu.items.iter().map(|item| text_width(&item.label) + if matches!(item.action, Action::Submenu(_)) { arrow } else { 0 }).max().unwrap_or(0);
    (widest + 4 * BORDER, menu.items.len() as i32 * entry_height() + 2 * BORDER)
}

impl OpenMenu {
    /// The tree's first menu opened with its top-left corner at the pointer `at`, moved back
    /// inside a window of `area` pixels where it would leave it (as freeglut keeps menus on
    /// the screen).
    pub fn open(tree: MenuTree, at: (i32, i32), area: (i32, i32)) -> Option<OpenMenu> {
        let root = tree.menus.first()?;
        let (width, height) = box_size(root);
        let x = if at.0 + width > area.0 { at.0 - width } else { at.0 };
        let y = if at.1 + height > area.1 { (at.1 - height).max(0) } else { at.1 };
        let level = Level { menu: 0, x: x.max(0), y, width, height, highlighted: None };
        let mut open = OpenMenu { tree, levels: vec![level], area };
        open.pointer_moved(at);
        Some(open)
    }

    /// The level and entry under `at`, the deepest level first.
    fn entry_at(&self, at: (i32, i32)) -> Option<(usize, usize)> {
        self.levels.iter().enumerate().rev().find_map(|(depth, level)| {
            let (x, y) = (at.0 - level.x, at.1 - level.y);
            let inside = x >= BORDER && x < level.width - BORDER && y >= BORDER && y < level.height - BORDER;
            let entry = ((y - BORDER) / entry_height()) as usize;
            (inside && entry < self.tree.menus[level.menu].items.len()).then_some((depth, entry))
        })
    }

    /// Follows the pointer: the entry under it is highlighted, a submenu entry opens its menu,
    /// deeper levels under another entry close.
    pub fn pointer_moved(&mut self, at: (i32, i32)) -> Outcome {
        let before = self.levels.clone();
        match self.entry_at(at) {
            Some((depth, entry)) => {
                self.levels.truncate(depth + 1);
                self.levels[depth].highlighted = Some(entry);
                if let Action::Submenu(sub) = self.tree.menus[self.levels[depth].menu].items[entry].action {
                    self.open_submenu(depth, entry, sub);
                }
            }
            None => {
                // Off every level: the deepest one's highlight goes, open submenus stay.
                if let Some(last) = self.levels.last_mut() {
                    last.highlighted = None;
                }
            }
        }
        Outcome::Open { redraw: before != self.levels }
    }

    /// Opens menu `sub` beside entry `entry` of level `depth`: to its right, or to its left
    /// where the window ends, and moved up where it would pass the bottom.
    fn open_submenu(&mut self, depth: usize, entry: usize, sub: usize) {
        let Some(menu) = self.tree.menus.get(sub) else { return };
        let parent = &self.levels[depth];
        let (width, height) = box_size(menu);
        let mut x = parent.x + parent.width;
        if x + width > self.area.0 {
            x = parent.x - width;
        }
        let mut y = parent.y + entry as i32 * entry_height();
        if y + height > self.area.1 {
            y = (y - (height - entry_height() - 2 * BORDER)).max(0);
        }
        self.levels.push(Level { menu: sub, x: x.max(0), y, width, height, highlighted: None });
    }

    /// A mouse button pressed or released at `at`: on an entry, chooses it (a submenu's entry
    /// does nothing); elsewhere a press closes the menu and a release (the end
    /// of the click that opened it) leaves it open.
    pub fn button(&mut self, pressed: bool, at: (i32, i32)) -> Outcome {
        self.pointer_moved(at);
        match self.entry_at(at) {
            Some((depth, entry)) => {
                let menu = &self.tree.menus[self.levels[depth].menu];
                match menu.items[entry].action {
                    Action::Entry => Outcome::Chosen { menu: menu.id, item: entry + 1 },
                    Action::Submenu(_) => Outcome::Open { redraw: false },
                }
            }
            None if pressed => Outcome::Closed,
            None => Outcome::Open { redraw: false },
        }
    }

    /// Draws every open level into `pixels`, rows top first, `width` pixels a row (0x00RRGGBB).
    pub fn draw(&self, pixels: &mut [u32], width: usize) {
        let height = (pixels.len() / width.max(1)) as i32;
        let mut canvas = Canvas { pixels, width: width as i32, height };
        for level in &self.levels {
            draw_level(&mut canvas, level, &self.tree.menus[level.menu]);
        }
    }
}

/// A window's pixels, clipped.
struct Canvas<'a> {
    pixels: &'a mut [u32],
    width: i32,
    height: i32,
}

impl Canvas<'_> {
    fn fill(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, colour: u32) {
        let (x0, x1) = (x0.max(0), x1.min(self.width));
        for y in y0.max(0)..y1.min(self.height) {
            if x0 < x1 {
                let row = (y * self.width) as usize;
                self.pixels[row + x0 as usize..row + x1 as usize].fill(colour);
            }
        }
    }

    fn text(&mut self, x: i32, baseline: i32, text: &str, colour: u32) {
        let Some(font) = font() else { return };
        let mut pen = x;
        for glyph in text.bytes().filter_map(|c| font.glyph(c as i32)) {
            let row_bytes = (glyph.width as usize).div_ceil(8);
            // Rows are kept bottom first, the bottom one `y_origin` below the baseline.
            for row in 0..glyph.height {
                let y = baseline - 1 + glyph.y_origin as i32 - row;
                for col in 0..glyph.width {
                    let byte = glyph.bits[row as usize * row_bytes + col as usize / 8];
                    if byte & (0x80 >> (col % 8)) != 0 {
                        let x = pen - glyph.x_origin as i32 + col;
                        self.fill(x, y, x + 1, y + 1, colour);
                    }
                }
            }
            pen += glyph.advance as i32;
        }
    }

    /// A triangle pointing right, filling rows `top..bottom`, from `left` to `tip`.
    fn arrow(&mut self, left: i32, tip: i32, top: i32, bottom: i32, colour: u32) {
        let middle = (top + bottom) as f32 / 2.0;
        let half = ((bottom - top) as f32 / 2.0).max(1.0);
        for y in top..bottom {
            let reach = 1.0 - ((y as f32 + 0.5 - middle).abs() / half);
            let right = left + ((tip - left) as f32 * reach).round() as i32;
            self.fill(left, y, right, y + 1, colour);
        }
    }
}

fn draw_level(canvas: &mut Canvas, level: &Level, menu: &Menu) {
    let (x, y, w, h) = (level.x, level.y, level.width, level.height);
    // The bevel: light on the top and left, dark on the bottom and right.
    canvas.fill(x, y, x + w, y + h, DARK);
    canvas.fill(x, y, x + w - BORDER, y + BORDER, LIGHT);
    canvas.fill(x, y, x + BORDER, y + h - BORDER, LIGHT);
    canvas.fill(x + BORDER, y + BORDER, x + w - BORDER, y + h - BORDER, BACKGROUND);
    let entry_h = entry_height();
    for (i, item) in menu.items.iter().enumerate() {
        let top = y + BORDER + i as i32 * entry_h;
        if level.highlighted == Some(i) {
            canvas.fill(x + BORDER, top, x + w - BORDER, top + entry_h, LIGHT);
        }
        // freeglut's baseline, a third of an entry above its bottom.
        let baseline = y + (i as i32 + 1) * entry_h - ((entry_h as f32 * 0.3) as i32 - BORDER);
        canvas.text(x + 2 * BORDER, baseline, &item.label, TEXT);
        if matches!(item.action, Action::Submenu(_)) {
            let left = x + w - 2 - text_width("_");
            canvas.arrow(left, x + w - 2, top + BORDER, top + entry_h - BORDER, TEXT);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn item(label: &str, action: Action) -> Item {
        Item { label: label.into(), action }
    }

    /// A root menu (id 1) with two entries and a submenu (id 2) with one.
    fn tree() -> MenuTree {
        MenuTree {
            menus: vec![
                Menu { id: 1, items: vec![item("Red", Action::Entry), item("Green", Action::Entry), item("More", Action::Submenu(1))] },
                Menu { id: 2, items: vec![item("Blue", Action::Entry)] },
            ],
        }
    }

    /// The middle of entry `entry` of a level at `origin`.
    fn on_entry(origin: (i32, i32), entry: i32) -> (i32, i32) {
        (origin.0 + 10, origin.1 + BORDER + entry * entry_height() + entry_height() / 2)
    }

    #[test]
    fn opens_at_the_pointer_and_a_release_there_keeps_it_open() {
        let mut menu = OpenMenu::open(tree(), (20, 30), (300, 300)).unwrap();
        assert_eq!((menu.levels[0].x, menu.levels[0].y), (20, 30));
        assert_eq!(menu.button(false, (20, 30)), Outcome::Open { redraw: false });
    }

    #[test]
    fn a_click_on_an_entry_chooses_it() {
        let mut menu = OpenMenu::open(tree(), (20, 30), (300, 300)).unwrap();
        assert_eq!(menu.button(true, on_entry((20, 30), 1)), Outcome::Chosen { menu: 1, item: 2 });
    }

    #[test]
    fn a_submenu_opens_beside_its_entry_and_its_entries_choose_from_it() {
        let mut menu = OpenMenu::open(tree(), (20, 30), (300, 300)).unwrap();
        assert_eq!(menu.pointer_moved(on_entry((20, 30), 2)), Outcome::Open { redraw: true });
        assert_eq!(menu.levels.len(), 2);
        let sub = (menu.levels[1].x, menu.levels[1].y);
        assert_eq!(sub, (20 + menu.levels[0].width, 30 + 2 * entry_height()));
        assert_eq!(menu.button(false, on_entry(sub, 0)), Outcome::Chosen { menu: 2, item: 1 });
        // Back on the root's first entry, the submenu closes.
        menu.pointer_moved(on_entry((20, 30), 0));
        assert_eq!(menu.levels.len(), 1);
    }

    #[test]
    fn a_press_outside_closes_and_a_submenu_entry_chooses_nothing() {
        let mut menu = OpenMenu::open(tree(), (20, 30), (300, 300)).unwrap();
        assert_eq!(menu.button(true, on_entry((20, 30), 2)), Outcome::Open { redraw: false });
        assert_eq!(menu.button(true, (290, 290)), Outcome::Closed);
    }

    #[test]
    fn stays_inside_the_window() {
        let menu = OpenMenu::open(tree(), (290, 290), (300, 300)).unwrap();
        let level = &menu.levels[0];
        assert!(level.x + level.width <= 300 && level.y + level.height <= 300, "{:?}", level);
    }

    #[test]
    fn draws_the_highlight_white_and_labels_black_inside_its_box() {
        let mut menu = OpenMenu::open(tree(), (0, 0), (200, 200)).unwrap();
        menu.pointer_moved(on_entry((0, 0), 0));
        let mut pixels = vec![0x123456u32; 200 * 200];
        menu.draw(&mut pixels, 200);
        let level = &menu.levels[0];
        let inside = |i: usize| (i % 200) < level.width as usize && (i / 200) < level.height as usize;
        assert!(pixels.iter().enumerate().all(|(i, &p)| inside(i) || p == 0x123456), "drawn outside its box");
        let row_of_entry = |e: i32| (BORDER + e * entry_height() + 1) as usize * 200 + 3;
        assert_eq!(pixels[row_of_entry(0)], LIGHT);
        assert_eq!(pixels[row_of_entry(1)], BACKGROUND);
        assert!(pixels.contains(&TEXT));
    }
}
