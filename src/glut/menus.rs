//! GLUT's pop-up menus: the menu tree a program builds (glutCreateMenu, glutAddMenuEntry,
//! glutAddSubMenu, glutChangeTo*, glutRemoveMenuItem, glutDestroyMenu), the menus attached to a
//! window's mouse buttons, and the choice of an entry. Headless, choices come from the input
//! script (`menu BUTTON VALUE`); in a real window, glint draws the pop-up from the same tree
//! ([`snapshot`]) and reports the entry picked.
//!
//! As in freeglut, menu ids count up from 1 and are never reused, items are numbered from 1,
//! and a menu cannot be changed while one is open (in use).

use super::callbacks::{IntFn, VoidFn};
use super::{glut, Glut};
use crate::gl::report_once;
use std::os::raw::c_int;

/// The mouse buttons a menu can be attached to: left, middle and right (freeglut's
/// FREEGLUT_MAX_MENUS).
pub const MENU_BUTTONS: usize = 3;

/// One menu: its items and the callback its entries' values go to.
pub struct Menu {
    pub id: c_int,
    pub callback: IntFn,
    pub items: Vec<MenuItem>,
    /// glutMenuDestroyFunc: called when the menu is destroyed.
    pub on_destroy: VoidFn,
    /// glutSetMenuData / glutGetMenuData.
    pub data: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub struct MenuItem {
    pub label: String,
    pub kind: ItemKind,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ItemKind {
    /// An entry: choosing it calls the menu's callback with this value.
    Entry(c_int),
    /// A cascading submenu (by menu id).
    SubMenu(c_int),
}

/// A menu opened on a window (by its attached button, or by a scripted choice).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OpenMenu {
    /// The window whose button opened it: its callbacks run with this window current.
    pub window: c_int,
    pub menu: c_int,
    /// Where it opened, in the window's coordinates (top-left origin).
    pub position: (c_int, c_int),
}

/// An entry picked in an open menu: the menu that holds it (the top menu or one of its
/// submenus) and its item number (from 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pick {
    pub menu: c_int,
    pub item: usize,
}

/// A menu as a pop-up shows it: the labels, with submenus expanded.
#[derive(Clone, Debug, PartialEq)]
pub struct MenuView {
    pub id: c_int,
    pub items: Vec<ItemView>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ItemView {
    pub label: String,
    /// None for an entry, the submenu otherwise.
    pub submenu: Option<MenuView>,
}

/// Menus and their use, kept in [`Glut`].
pub struct Menus {
    pub menus: Vec<Menu>,
    pub current: c_int,
    next_id: c_int,
    pub open: Option<OpenMenu>,
    /// glutMenuStatusFunc and glutMenuStateFunc: global in freeglut, not per window.
    pub status_callback: Option<unsafe extern "C" fn(c_int, c_int, c_int)>,
    pub state_callback: IntFn,
}

impl Menus {
    pub const fn new() -> Menus {
        Menus { menus: Vec::new(), current: 0, next_id: 1, open: None, status_callback: None, state_callback: None }
    }

    pub fn get(&self, id: c_int) -> Option<&Menu> {
        self.menus.iter().find(|m| m.id == id)
    }

    fn get_mut(&mut self, id: c_int) -> Option<&mut Menu> {
        self.menus.iter_mut().find(|m| m.id == id)
    }

    /// The current menu, for a change to it; None (with the reason said once) when there is
    /// none or a menu is open.
    fn current_for_change(&mut self, call: &str) -> Option<&mut Menu> {
        if self.open.is_some() {
            report_once(&format!("{call}: menus cannot be changed while one is in use; the call is ignored"));
            return None;
        }
        let id = self.current;
        self.get_mut(id)
    }

    /// The entry whose value is `value` in `menu` or its submenus, depth first in item order.
    pub fn find_value(&self, menu: c_int, value: c_int) -> Option<Pick> {
        self.find_value_from(menu, value, &mut Vec::new())
    }

    fn find_value_from(&self, menu: c_int, value: c_int, seen: &mut Vec<c_int>) -> Option<Pick> {
        if seen.contains(&menu) {
            return None;
        }
        seen.push(menu);
        let items = &self.get(menu)?.items;
        items.iter().enumerate().find_map(|(i, item)| match item.kind {
            ItemKind::Entry(v) if v == value => Some(Pick { menu, item: i + 1 }),
            ItemKind::Entry(_) => None,
            ItemKind::SubMenu(sub) => self.find_value_from(sub, value, seen),
        })
    }

    /// The labels of `menu` with its submenus, for drawing; a submenu that contains itself is
    /// shown once.
    pub fn view(&self, menu: c_int) -> Option<MenuView> {
        self.view_from(menu, &mut Vec::new())
    }

    fn view_from(&self, menu: c_int, path: &mut Vec<c_int>) -> Option<MenuView> {
        let found = self.get(menu)?;
        path.push(menu);
        let items = found
            .items
            .iter()
            .map(|item| ItemView {
                label: item.label.clone(),
                submenu: match item.kind {
                    ItemKind::SubMenu(sub) if !path.contains(&sub) => self.view_from(sub, path),
                    _ => None,
                },
            })
            .collect();
        path.pop();
        Some(MenuView { id: menu, items })
    }
}

/// glutCreateMenu: a new, empty menu that becomes the current menu.
pub fn create(callback: IntFn) -> c_int {
    let mut g = glut();
    if g.menus.open.is_some() {
        report_once("glutCreateMenu: menus cannot be created while one is in use; the call is ignored");
        return 0;
    }
    let id = g.menus.next_id;
    g.menus.next_id += 1;
    g.menus.menus.push(Menu { id, callback, items: Vec::new(), on_destroy: None, data: 0 });
    g.menus.current = id;
    id
}

/// glutDestroyMenu: the menu goes, with every attachment of it and every item leading to it;
/// its destroy callback runs with it as the current menu.
pub fn destroy(id: c_int) {
    let on_destroy = {
        let mut g = glut();
        let Some(at) = g.menus.menus.iter().position(|m| m.id == id) else { return };
        if g.menus.open.is_some_and(|open| open.menu == id) {
            g.menus.open = None;
        }
        for window in g.windows.iter_mut() {
            for slot in window.menus.iter_mut().filter(|slot| **slot == id) {
                *slot = 0;
            }
        }
        for menu in g.menus.menus.iter_mut() {
            menu.items.retain(|item| item.kind != ItemKind::SubMenu(id));
        }
        g.menus.menus[at].on_destroy
    };
    if let Some(f) = on_destroy {
        let saved = std::mem::replace(&mut glut().menus.current, id);
        // SAFETY: the program's own callback, called as freeglut calls it.
        unsafe { f() };
        glut().menus.current = saved;
    }
    let mut g = glut();
    g.menus.menus.retain(|m| m.id != id);
    if g.menus.current == id {
        g.menus.current = 0;
    }
}

/// glutSetMenu: an unknown id changes nothing.
pub fn set_current(id: c_int) {
    let mut g = glut();
    if g.menus.get(id).is_some() {
        g.menus.current = id;
    }
}

/// glutAddMenuEntry.
pub fn add_entry(label: String, value: c_int) {
    if let Some(menu) = glut().menus.current_for_change("glutAddMenuEntry") {
        menu.items.push(MenuItem { label, kind: ItemKind::Entry(value) });
    }
}

/// glutAddSubMenu: an unknown submenu adds nothing.
pub fn add_submenu(label: String, submenu: c_int) {
    let mut g = glut();
    if g.menus.get(submenu).is_none() {
        return;
    }
    if let Some(menu) = g.menus.current_for_change("glutAddSubMenu") {
        menu.items.push(MenuItem { label, kind: ItemKind::SubMenu(submenu) });
    }
}

/// glutChangeToMenuEntry and glutChangeToSubMenu: item `item` (from 1) of the current menu
/// becomes `kind`; an item that does not exist changes nothing.
pub fn change_item(call: &str, item: c_int, label: String, kind: ItemKind) {
    let mut g = glut();
    if let ItemKind::SubMenu(sub) = kind {
        if g.menus.get(sub).is_none() {
            return;
        }
    }
    let Some(menu) = g.menus.current_for_change(call) else { return };
    if let Some(slot) = item_index(menu, item).map(|i| &mut menu.items[i]) {
        *slot = MenuItem { label, kind };
    }
}

/// glutRemoveMenuItem: the items after it move up one.
pub fn remove_item(item: c_int) {
    if let Some(menu) = glut().menus.current_for_change("glutRemoveMenuItem") {
        if let Some(i) = item_index(menu, item) {
            menu.items.remove(i);
        }
    }
}

fn item_index(menu: &Menu, item: c_int) -> Option<usize> {
    let index = usize::try_from(item).ok()?.checked_sub(1)?;
    (index < menu.items.len()).then_some(index)
}

/// glutAttachMenu / glutDetachMenu: the current menu on `button` of the current window (0
/// detaches).
pub fn attach(button: c_int, attach: bool) {
    let mut g = glut();
    let menu = if attach { g.menus.current } else { 0 };
    if attach && menu == 0 {
        return;
    }
    let Some(slot) = usize::try_from(button).ok().filter(|&b| b < MENU_BUTTONS) else { return };
    if let Some(window) = g.current() {
        window.menus[slot] = menu;
    }
}

/// glutSetMenuData.
pub fn set_data(data: usize) {
    let mut g = glut();
    let id = g.menus.current;
    if let Some(menu) = g.menus.get_mut(id) {
        menu.data = data;
    }
}

/// glutGetMenuData.
pub fn data() -> usize {
    let g = glut();
    g.menus.get(g.menus.current).map_or(0, |m| m.data)
}

/// glutMenuDestroyFunc: for the current menu.
pub fn set_destroy_callback(callback: VoidFn) {
    let mut g = glut();
    let id = g.menus.current;
    if let Some(menu) = g.menus.get_mut(id) {
        menu.on_destroy = callback;
    }
}

/// The number of items of the current menu (glutGet(GLUT_MENU_NUM_ITEMS)).
pub fn current_item_count(g: &Glut) -> c_int {
    g.menus.get(g.menus.current).map_or(0, |m| m.items.len() as c_int)
}

/// The menu open now and what it shows, for a window system that draws it.
pub fn snapshot() -> Option<(OpenMenu, MenuView)> {
    let g = glut();
    let open = g.menus.open?;
    Some((open, g.menus.view(open.menu)?))
}

/// Opens `menu` on `window` at `position`: the menu status and state callbacks run with the
/// window current and the menu current, as freeglut calls them.
pub fn open(window: c_int, menu: c_int, position: (c_int, c_int)) {
    glut().menus.open = Some(OpenMenu { window, menu, position });
    report_status(window, menu, super::enums::GLUT_MENU_IN_USE, position);
}

/// Closes the open menu, picking `pick` (or nothing): first the status callbacks say the menu
/// is no longer in use, then the callback of the menu holding the entry gets its value, with
/// the window the menu opened on current and that menu current; the current window and menu
/// are restored afterwards, as in freeglut. A pick of a submenu item, or of an item that does
/// not exist, closes the menu without a choice.
pub fn close(pick: Option<Pick>, position: (c_int, c_int)) {
    let Some(open) = glut().menus.open.take() else { return };
    report_status(open.window, open.menu, super::enums::GLUT_MENU_NOT_IN_USE, position);
    let chosen = {
        let g = glut();
        pick.and_then(|p| {
            let menu = g.menus.get(p.menu)?;
            match menu.items.get(p.item.checked_sub(1)?)?.kind {
                ItemKind::Entry(value) => Some((p.menu, menu.callback?, value)),
                ItemKind::SubMenu(_) => None,
            }
        })
    };
    let Some((menu, callback, value)) = chosen else { return };
    let (saved_window, saved_menu) = {
        let g = glut();
        (g.current_window, g.menus.current)
    };
    super::events::make_window_current(open.window);
    glut().menus.current = menu;
    // SAFETY: the program's own menu callback, called as freeglut calls it.
    unsafe { callback(value) };
    super::events::make_window_current(saved_window);
    glut().menus.current = saved_menu;
}

/// The menu status callbacks (glutMenuStateFunc, glutMenuStatusFunc), with `window` and `menu`
/// current, as freeglut leaves them.
fn report_status(window: c_int, menu: c_int, status: c_int, (x, y): (c_int, c_int)) {
    let (state, status_fn) = {
        let g = glut();
        (g.menus.state_callback, g.menus.status_callback)
    };
    if state.is_none() && status_fn.is_none() {
        return;
    }
    super::events::make_window_current(window);
    glut().menus.current = menu;
    // SAFETY: the program's own callbacks.
    unsafe {
        if let Some(f) = state {
            f(status);
        }
        if let Some(f) = status_fn {
            f(status, x, y);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(label: &str, value: c_int) -> MenuItem {
        MenuItem { label: label.into(), kind: ItemKind::Entry(value) }
    }

    fn menus_with(tree: Vec<(c_int, Vec<MenuItem>)>) -> Menus {
        let mut menus = Menus::new();
        for (id, items) in tree {
            menus.menus.push(Menu { id, callback: None, items, on_destroy: None, data: 0 });
        }
        menus
    }

    #[test]
    fn values_are_found_depth_first_through_submenus() {
        let sub = MenuItem { label: "More".into(), kind: ItemKind::SubMenu(2) };
        let menus = menus_with(vec![(1, vec![entry("a", 1), sub, entry("c", 3)]), (2, vec![entry("b", 2), entry("c again", 3)])]);
        assert_eq!(menus.find_value(1, 1), Some(Pick { menu: 1, item: 1 }));
        assert_eq!(menus.find_value(1, 2), Some(Pick { menu: 2, item: 1 }));
        assert_eq!(menus.find_value(1, 3), Some(Pick { menu: 2, item: 2 }), "the submenu comes first in item order");
        assert_eq!(menus.find_value(1, 9), None);
        assert_eq!(menus.find_value(7, 1), None, "an unknown menu");
    }

    #[test]
    fn a_menu_containing_itself_is_searched_and_shown_once() {
        let menus = menus_with(vec![(1, vec![MenuItem { label: "me".into(), kind: ItemKind::SubMenu(1) }, entry("x", 5)])]);
        assert_eq!(menus.find_value(1, 5), Some(Pick { menu: 1, item: 2 }));
        let view = menus.view(1).unwrap();
        assert_eq!(view.items.len(), 2);
        assert_eq!(view.items[0].submenu, None);
    }
}
