//! Headless run settings, read once from the environment (see glut/README.md).

use std::path::PathBuf;

#[derive(Clone, Debug, PartialEq)]
pub enum Keep {
    /// Every finished frame overwrites one file: the last one stays.
    Last,
    All,
    /// 0-based frame numbers.
    Frames(Vec<u64>),
}

#[derive(Clone, Debug)]
pub struct Config {
    /// Output path pattern; `None` means `<program>.png` in the working directory.
    pub output: Option<String>,
    pub frames: u64,
    pub keep: Keep,
    pub events: Vec<crate::events::Scheduled>,
    pub size: Option<(i32, i32)>,
    pub frame_ms: f64,
}

pub const ENV_OUTPUT: &str = "FIXEDGL_GLUT_OUTPUT";
pub const ENV_FRAMES: &str = "FIXEDGL_GLUT_FRAMES";
pub const ENV_KEEP: &str = "FIXEDGL_GLUT_KEEP";
pub const ENV_EVENTS: &str = "FIXEDGL_GLUT_EVENTS";
pub const ENV_SIZE: &str = "FIXEDGL_GLUT_SIZE";
pub const ENV_FRAME_MS: &str = "FIXEDGL_GLUT_FRAME_MS";

fn var(name: &str) -> Option<String> {
    std::env::var(name).ok().filter(|v| !v.trim().is_empty())
}

impl Config {
    pub fn from_env() -> Result<Config, String> {
        let frames = match var(ENV_FRAMES) {
            Some(v) => v.trim().parse::<u64>().map_err(|_| format!("{ENV_FRAMES}: not a count: {v}"))?.max(1),
            None => 1,
        };
        let keep = match var(ENV_KEEP) {
            Some(v) => parse_keep(&v).map_err(|e| format!("{ENV_KEEP}: {e}"))?,
            None => Keep::Last,
        };
        let events = match var(ENV_EVENTS) {
            Some(v) => {
                let text = match v.strip_prefix('@') {
                    Some(path) => std::fs::read_to_string(path).map_err(|e| format!("{ENV_EVENTS}: {path}: {e}"))?,
                    None => v,
                };
                crate::events::parse_script(&text).map_err(|e| format!("{ENV_EVENTS}: {e}"))?
            }
            None => Vec::new(),
        };
        let size = match var(ENV_SIZE) {
            Some(v) => Some(parse_size(&v).ok_or_else(|| format!("{ENV_SIZE}: expected WxH, got {v}"))?),
            None => None,
        };
        let frame_ms = match var(ENV_FRAME_MS) {
            Some(v) => v.trim().parse::<f64>().ok().filter(|x| *x >= 0.0).ok_or_else(|| format!("{ENV_FRAME_MS}: {v}"))?,
            None => 1000.0 / 60.0,
        };
        Ok(Config { output: var(ENV_OUTPUT), frames, keep, events, size, frame_ms })
    }

    pub fn keeps(&self, frame: u64) -> bool {
        match &self.keep {
            Keep::Last | Keep::All => true,
            Keep::Frames(list) => list.contains(&frame),
        }
    }

    /// The file a kept frame of a window goes to.
    pub fn path_for(&self, program: &str, window: i32, frame: u64) -> PathBuf {
        let base = self.output.clone().unwrap_or_else(|| format!("{program}.png"));
        let (stem, ext) = match base.rfind('.') {
            Some(i) if !base[i..].contains('/') => (base[..i].to_string(), base[i..].to_string()),
            _ => (base.clone(), ".png".to_string()),
        };
        let mut stem = stem;
        let numbered = self.keep != Keep::Last;
        if let Some(expanded) = expand_frame(&stem, frame) {
            stem = expanded;
        } else if numbered {
            stem = format!("{stem}-{frame:04}");
        }
        if window != 1 {
            stem = format!("{stem}-w{window}");
        }
        PathBuf::from(format!("{stem}{ext}"))
    }
}

/// Replaces `%d` or `%0Nd` with the frame number.
fn expand_frame(s: &str, frame: u64) -> Option<String> {
    let i = s.find('%')?;
    let rest = &s[i + 1..];
    let d = rest.find('d')?;
    let spec = &rest[..d];
    if !spec.chars().all(|c| c.is_ascii_digit()) {
        return None;
    }
    let width: usize = spec.parse().unwrap_or(0);
    Some(format!("{}{:0width$}{}", &s[..i], frame, &rest[d + 1..]))
}

pub fn parse_size(v: &str) -> Option<(i32, i32)> {
    let (w, h) = v.trim().split_once(['x', 'X'])?;
    let (w, h) = (w.trim().parse().ok()?, h.trim().parse().ok()?);
    (w > 0 && h > 0).then_some((w, h))
}

pub fn parse_keep(v: &str) -> Result<Keep, String> {
    match v.trim() {
        "last" => return Ok(Keep::Last),
        "all" => return Ok(Keep::All),
        _ => {}
    }
    let mut out = Vec::new();
    for item in v.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let bad = || format!("bad frame list item {item:?}");
        match item.split_once('-') {
            Some((a, b)) => {
                let (a, b): (u64, u64) = (a.parse().map_err(|_| bad())?, b.parse().map_err(|_| bad())?);
                out.extend(a..=b);
            }
            None => out.push(item.parse().map_err(|_| bad())?),
        }
    }
    Ok(Keep::Frames(out))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(output: Option<&str>, keep: Keep) -> Config {
        Config { output: output.map(String::from), frames: 1, keep, events: vec![], size: None, frame_ms: 16.0 }
    }

    #[test]
    fn output_names() {
        assert_eq!(cfg(None, Keep::Last).path_for("cube", 1, 7), PathBuf::from("cube.png"));
        assert_eq!(cfg(None, Keep::All).path_for("cube", 1, 7), PathBuf::from("cube-0007.png"));
        assert_eq!(cfg(Some("out/f%03d.png"), Keep::All).path_for("x", 1, 7), PathBuf::from("out/f007.png"));
        assert_eq!(cfg(Some("a.png"), Keep::Last).path_for("x", 2, 0), PathBuf::from("a-w2.png"));
    }

    #[test]
    fn keep_lists_and_sizes() {
        assert_eq!(parse_keep("1, 3-5").unwrap(), Keep::Frames(vec![1, 3, 4, 5]));
        assert!(parse_keep("x").is_err());
        assert_eq!(parse_size("640x480"), Some((640, 480)));
        assert_eq!(parse_size("0x480"), None);
    }
}
