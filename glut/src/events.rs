//! Scripted input: `FIXEDGL_GLUT_EVENTS` lists events delivered between frames.
//!
//! Grammar: items separated by `;` or newlines, each `FRAME:KIND[:ARGS...]`;
//! the event is delivered before frame FRAME (0-based) is drawn, in the order
//! written. Kinds:
//!   key:K            keyboard then keyboard-up (K: a character, `esc`, `space`,
//!                    `enter`, `tab`, `backspace`, `delete`, `colon`, `semicolon`, or a code `0x1b` / `#27`)
//!   keydown:K / keyup:K
//!   special:S        special then special-up (S: f1..f12, left, up, right, down,
//!                    pageup, pagedown, home, end, insert, or a number)
//!   specialdown:S / specialup:S
//!   mouse:B:down|up:X:Y   (B: left, middle, right, or a number; 3/4 = wheel)
//!   click:B:X:Y      mouse down then up
//!   motion:X:Y       motion with a button held;  passive:X:Y  without
//!   mods:LIST        modifiers seen by later events (shift,ctrl,alt; empty clears)
//!   menu:B:N         picks entry N (1-based) of the menu attached to button B
//!   reshape:W:H      resizes the window
//!   close            closes the window (as the window manager would)

#[derive(Clone, Debug, PartialEq)]
pub enum Event {
    Key { key: u8, down: bool, up: bool },
    Special { key: i32, down: bool, up: bool },
    Mouse { button: i32, down: bool, x: i32, y: i32 },
    Motion { x: i32, y: i32, active: bool },
    Modifiers(i32),
    Menu { button: i32, item: usize },
    Reshape { w: i32, h: i32 },
    Close,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Scheduled {
    pub frame: u64,
    pub event: Event,
}

pub const ACTIVE_SHIFT: i32 = 1;
pub const ACTIVE_CTRL: i32 = 2;
pub const ACTIVE_ALT: i32 = 4;

fn key_code(s: &str) -> Result<u8, String> {
    let named = match s.to_ascii_lowercase().as_str() {
        "esc" | "escape" => Some(27),
        "space" => Some(b' '),
        "enter" | "return" => Some(13),
        "tab" => Some(9),
        "backspace" => Some(8),
        "delete" | "del" => Some(127),
        "colon" => Some(b':'),
        "semicolon" => Some(b';'),
        _ => None,
    };
    if let Some(c) = named {
        return Ok(c);
    }
    if let Some(hex) = s.strip_prefix("0x") {
        return u8::from_str_radix(hex, 16).map_err(|_| format!("bad key {s:?}"));
    }
    if let Some(dec) = s.strip_prefix('#') {
        return dec.parse().map_err(|_| format!("bad key {s:?}"));
    }
    match s.as_bytes() {
        [c] => Ok(*c),
        _ => Err(format!("bad key {s:?}")),
    }
}

fn special_code(s: &str) -> Result<i32, String> {
    let l = s.to_ascii_lowercase();
    if let Some(n) = l.strip_prefix('f').and_then(|n| n.parse::<i32>().ok()) {
        if (1..=12).contains(&n) {
            return Ok(n);
        }
    }
    Ok(match l.as_str() {
        "left" => 100,
        "up" => 101,
        "right" => 102,
        "down" => 103,
        "pageup" => 104,
        "pagedown" => 105,
        "home" => 106,
        "end" => 107,
        "insert" => 108,
        _ => return l.parse().map_err(|_| format!("bad special key {s:?}")),
    })
}

fn button(s: &str) -> Result<i32, String> {
    Ok(match s.to_ascii_lowercase().as_str() {
        "left" => 0,
        "middle" => 1,
        "right" => 2,
        other => other.parse().map_err(|_| format!("bad button {s:?}"))?,
    })
}

fn int(s: &str) -> Result<i32, String> {
    s.trim().parse().map_err(|_| format!("bad number {s:?}"))
}

fn parse_event(kind: &str, args: &[&str]) -> Result<Vec<Event>, String> {
    let need = |n: usize| {
        if args.len() == n { Ok(()) } else { Err(format!("{kind}: expected {n} argument(s), got {}", args.len())) }
    };
    let ev = match kind {
        "key" | "keydown" | "keyup" => {
            // `key::` (a colon) splits into two empty arguments: rejoin them.
            let k = key_code(&args.join(":"))?;
            Event::Key { key: k, down: kind != "keyup", up: kind != "keydown" }
        }
        "special" | "specialdown" | "specialup" => {
            need(1)?;
            Event::Special { key: special_code(args[0])?, down: kind != "specialup", up: kind != "specialdown" }
        }
        "mouse" => {
            need(4)?;
            let down = match args[1] {
                "down" => true,
                "up" => false,
                s => return Err(format!("mouse: state must be down or up, got {s:?}")),
            };
            Event::Mouse { button: button(args[0])?, down, x: int(args[2])?, y: int(args[3])? }
        }
        "click" => {
            need(3)?;
            let (b, x, y) = (button(args[0])?, int(args[1])?, int(args[2])?);
            return Ok(vec![Event::Mouse { button: b, down: true, x, y }, Event::Mouse { button: b, down: false, x, y }]);
        }
        "motion" | "passive" => {
            need(2)?;
            Event::Motion { x: int(args[0])?, y: int(args[1])?, active: kind == "motion" }
        }
        "mods" => {
            let mut m = 0;
            for name in args.iter().flat_map(|a| a.split([',', '+'])).map(str::trim).filter(|s| !s.is_empty()) {
                m |= match name.to_ascii_lowercase().as_str() {
                    "shift" => ACTIVE_SHIFT,
                    "ctrl" | "control" => ACTIVE_CTRL,
                    "alt" => ACTIVE_ALT,
                    other => return Err(format!("mods: unknown modifier {other:?}")),
                };
            }
            Event::Modifiers(m)
        }
        "menu" => {
            need(2)?;
            let item = int(args[1])?;
            if item < 1 {
                return Err("menu: entries count from 1".into());
            }
            Event::Menu { button: button(args[0])?, item: item as usize }
        }
        "reshape" => {
            need(2)?;
            Event::Reshape { w: int(args[0])?.max(1), h: int(args[1])?.max(1) }
        }
        "close" => {
            need(0)?;
            Event::Close
        }
        other => return Err(format!("unknown event kind {other:?}")),
    };
    Ok(vec![ev])
}

pub fn parse_script(text: &str) -> Result<Vec<Scheduled>, String> {
    let mut out = Vec::new();
    for item in text.split([';', '\n']).map(str::trim).filter(|s| !s.is_empty() && !s.starts_with('#')) {
        let parts: Vec<&str> = item.split(':').collect();
        if parts.len() < 2 {
            return Err(format!("{item:?}: expected FRAME:KIND[:ARGS]"));
        }
        let frame: u64 = parts[0].trim().parse().map_err(|_| format!("{item:?}: bad frame number"))?;
        for event in parse_event(parts[1].trim(), &parts[2..]).map_err(|e| format!("{item:?}: {e}"))? {
            out.push(Scheduled { frame, event });
        }
    }
    out.sort_by_key(|s| s.frame); // stable: same-frame events keep their order
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_keys_mouse_and_order() {
        let s = parse_script("2:key:a; 1:special:up\n1:click:left:10:20; 3:key:esc; 4:mods:shift,ctrl; 5:key::").unwrap();
        assert_eq!(s[0].event, Event::Special { key: 101, down: true, up: true });
        assert_eq!(s[1].event, Event::Mouse { button: 0, down: true, x: 10, y: 20 });
        assert_eq!(s[2].event, Event::Mouse { button: 0, down: false, x: 10, y: 20 });
        assert_eq!(s[3], Scheduled { frame: 2, event: Event::Key { key: b'a', down: true, up: true } });
        assert_eq!(s[4].event, Event::Key { key: 27, down: true, up: true });
        assert_eq!(s[5].event, Event::Modifiers(3));
        assert_eq!(s[6].event, Event::Key { key: b':', down: true, up: true });
    }

    #[test]
    fn rejects_malformed_items() {
        assert!(parse_script("x:key:a").is_err());
        assert!(parse_script("1:key").is_err());
        assert!(parse_script("1:mouse:left:sideways:1:2").is_err());
        assert!(parse_script("1:warp").is_err());
    }
}
