//! Display lists.
//!
//! Every GL command that may be compiled is a closure over its decoded
//! arguments, built once by its C entry point (see `ffi`). Executing a command
//! calls the closure; compiling stores it. So the same code serves immediate
//! mode and display lists, and an argument error surfaces when the list runs,
//! as the spec says. Commands the spec executes at once even while compiling
//! (glGenLists, glNewList, glPixelStore, glReadPixels, glGet*, the client
//! array commands ...) go through `ffi::immediate`/`ffi::query` and never
//! reach [`Context::submit`]. Array draws read the arrays when called and
//! submit the decoded vertices (see `arrays`), so a list keeps the values.
//!
//! Names: glGenLists creates empty lists (glIsList is true for them, as in
//! GL 2.1 §5.4 and Mesa); they are kept as ranges, so glGenLists of a huge
//! range costs nothing. A list being executed is shared (`Arc`), so deleting
//! or redefining it from inside itself is safe: the running copy finishes.
//! Nesting stops at GL_MAX_LIST_NESTING (64): a glCallList deeper than that
//! is ignored, which also ends a list that calls itself.

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

use crate::context::Context;
use crate::error::{GlError, GlResult};

/// A recorded GL command.
pub type Command = Box<dyn Fn(&mut Context) -> GlResult + Send + Sync>;

/// GL_MAX_LIST_NESTING.
pub const MAX_LIST_NESTING: u32 = 64;

/// glNewList's mode.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ListMode {
    Compile,
    CompileAndExecute,
}

struct Compiling {
    name: u32,
    mode: ListMode,
    commands: Vec<Command>,
}

/// The display lists of a context.
#[derive(Default)]
pub struct DisplayLists {
    /// Lists defined by glNewList/glEndList.
    lists: HashMap<u32, Arc<Vec<Command>>>,
    /// Empty lists made by glGenLists: start → end (exclusive), disjoint.
    empty: BTreeMap<u32, u64>,
    compiling: Option<Compiling>,
    /// glListBase.
    pub base: u32,
    nesting: u32,
}

impl DisplayLists {
    /// Whether commands come from a display list being executed (glCallList).
    pub fn is_executing(&self) -> bool {
        self.nesting > 0
    }

    pub fn is_compiling(&self) -> bool {
        self.compiling.is_some()
    }

    /// GL_LIST_INDEX and GL_LIST_MODE.
    pub fn compiling_list(&self) -> Option<(u32, ListMode)> {
        self.compiling.as_ref().map(|c| (c.name, c.mode))
    }

    /// glIsList: a defined list, or an empty one glGenLists made.
    pub fn is_list(&self, name: u32) -> bool {
        self.lists.contains_key(&name) || self.empty.range(..=name).next_back().is_some_and(|(_, &end)| (name as u64) < end)
    }

    /// The first `range` consecutive unused names (not 0), if any.
    fn free_range(&self, range: u64) -> Option<u32> {
        let mut used: Vec<(u64, u64)> = self.empty.iter().map(|(&s, &e)| (s as u64, e)).collect();
        used.extend(self.lists.keys().map(|&k| (k as u64, k as u64 + 1)));
        used.sort_unstable();
        let mut first = 1u64;
        for (start, end) in used {
            if start >= first + range {
                break;
            }
            first = first.max(end);
        }
        (first + range <= 1 << 32).then_some(first as u32)
    }

    /// Removes names `first..end` from the empty ranges.
    fn cut_empty(&mut self, first: u64, end: u64) {
        let overlapping: Vec<(u32, u64)> = self
            .empty
            .range(..)
            .filter(|(&s, &e)| (s as u64) < end && e > first)
            .map(|(&s, &e)| (s, e))
            .collect();
        for (s, e) in overlapping {
            self.empty.remove(&s);
            if (s as u64) < first {
                self.empty.insert(s, first);
            }
            if e > end {
                self.empty.insert(end as u32, e);
            }
        }
    }
}

impl Context {
    /// Executes `command` now, records it in the list being compiled, or both.
    #[inline(always)]
    pub fn submit<F>(&mut self, command: F)
    where
        F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
    {
        // The common case inline (it is every glVertex and glColor of
        // immediate mode); compiling out of line.
        if self.lists.compiling.is_none() {
            let result = command(self);
            self.record(result);
        } else {
            self.submit_compiling(command);
        }
    }

    #[inline(never)]
    fn submit_compiling<F>(&mut self, command: F)
    where
        F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
    {
        match self.lists.compiling.as_ref().map(|c| c.mode) {
            None => {
                let result = command(self);
                self.record(result);
            }
            Some(mode) => {
                if mode == ListMode::CompileAndExecute {
                    let result = command(self);
                    self.record(result);
                }
                if let Some(compiling) = self.lists.compiling.as_mut() {
                    compiling.commands.push(Box::new(command));
                }
            }
        }
    }

    /// glGenLists: `range` consecutive unused names, made empty lists; 0 when impossible.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.state_change()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        let Some(first) = self.lists.free_range(range as u64) else {
            return Ok(0);
        };
        self.lists.empty.insert(first, first as u64 + range as u64);
        Ok(first)
    }

    /// glNewList.
    pub fn new_list(&mut self, name: u32, mode: ListMode) -> GlResult {
        self.state_change()?;
        if name == 0 {
            return Err(GlError::InvalidValue);
        }
        if self.lists.compiling.is_some() {
            return Err(GlError::InvalidOperation);
        }
        self.lists.compiling = Some(Compiling { name, mode, commands: Vec::new() });
        Ok(())
    }

    /// glEndList.
    pub fn end_list(&mut self) -> GlResult {
        self.state_change()?;
        let compiling = self.lists.compiling.take().ok_or(GlError::InvalidOperation)?;
        self.lists.cut_empty(compiling.name as u64, compiling.name as u64 + 1);
        self.lists.lists.insert(compiling.name, Arc::new(compiling.commands));
        Ok(())
    }

    /// glCallList (also used per name by glCallLists).
    pub fn call_list(&mut self, name: u32) -> GlResult {
        if self.lists.nesting >= MAX_LIST_NESTING {
            return Ok(());
        }
        let Some(list) = self.lists.lists.get(&name).cloned() else {
            return Ok(());
        };
        self.lists.nesting += 1;
        for command in list.iter() {
            let result = command(self);
            self.record(result);
        }
        self.lists.nesting -= 1;
        Ok(())
    }

    /// glDeleteLists.
    pub fn delete_lists(&mut self, first: u32, range: i32) -> GlResult {
        self.state_change()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        let end = (first as u64 + range as u64).min(1 << 32);
        self.lists.lists.retain(|&n, _| !((first as u64..end).contains(&(n as u64))));
        self.lists.cut_empty(first as u64, end);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Visual;
    use crate::framebuffer::ColorFormat;
    use std::sync::atomic::{AtomicU32, Ordering};

    fn context() -> Context {
        Context::new(Visual { format: ColorFormat::Rgba, depth_bits: 24, stencil_bits: 8, accum_bits: 0 })
    }

    /// A command counting its executions.
    fn counter(c: &mut Context, hits: &Arc<AtomicU32>) {
        let hits = hits.clone();
        c.submit(move |_| {
            hits.fetch_add(1, Ordering::Relaxed);
            Ok(())
        });
    }

    #[test]
    fn gen_lists_makes_empty_lists() {
        let mut c = context();
        assert_eq!(c.gen_lists(0), Ok(0));
        assert_eq!(c.gen_lists(-1), Err(GlError::InvalidValue));
        let a = c.gen_lists(3).unwrap();
        assert_eq!(a, 1);
        assert!(c.lists.is_list(1) && c.lists.is_list(3) && !c.lists.is_list(4));
        c.new_list(5, ListMode::Compile).unwrap();
        c.end_list().unwrap();
        assert_eq!(c.gen_lists(2), Ok(6));
        assert_eq!(c.gen_lists(1), Ok(4));
        c.delete_lists(2, 1).unwrap();
        assert!(c.lists.is_list(1) && !c.lists.is_list(2) && c.lists.is_list(3));
        assert_eq!(c.gen_lists(1), Ok(2));
        // A huge range is cheap, and an impossible one gives 0.
        let big = c.gen_lists(i32::MAX).unwrap();
        assert!(big > 0 && c.lists.is_list(big + (i32::MAX as u32 - 1)));
        assert_eq!(c.gen_lists(i32::MAX), Ok(0));
        assert_eq!(c.delete_lists(1, -1), Err(GlError::InvalidValue));
        c.delete_lists(0, i32::MAX).unwrap();
        c.delete_lists(i32::MAX as u32, i32::MAX).unwrap();
        assert!(!c.lists.is_list(big) && !c.lists.is_list(1));
    }

    #[test]
    fn new_list_and_end_list_errors() {
        let mut c = context();
        assert_eq!(c.new_list(0, ListMode::Compile), Err(GlError::InvalidValue));
        assert_eq!(c.end_list(), Err(GlError::InvalidOperation));
        c.new_list(1, ListMode::Compile).unwrap();
        assert_eq!(c.new_list(2, ListMode::Compile), Err(GlError::InvalidOperation));
        assert_eq!(c.lists.compiling_list(), Some((1, ListMode::Compile)));
        assert!(!c.lists.is_list(1), "a list exists only after glEndList");
        c.end_list().unwrap();
        assert!(c.lists.is_list(1));
    }

    #[test]
    fn compile_records_and_compile_and_execute_also_runs() {
        let mut c = context();
        let hits = Arc::new(AtomicU32::new(0));
        c.new_list(1, ListMode::Compile).unwrap();
        counter(&mut c, &hits);
        c.end_list().unwrap();
        assert_eq!(hits.load(Ordering::Relaxed), 0);
        c.new_list(2, ListMode::CompileAndExecute).unwrap();
        counter(&mut c, &hits);
        c.end_list().unwrap();
        assert_eq!(hits.load(Ordering::Relaxed), 1);
        c.call_list(1).unwrap();
        c.call_list(2).unwrap();
        assert_eq!(hits.load(Ordering::Relaxed), 3);
    }

    #[test]
    fn a_list_calling_itself_stops_at_the_nesting_limit() {
        let mut c = context();
        let hits = Arc::new(AtomicU32::new(0));
        c.new_list(7, ListMode::Compile).unwrap();
        counter(&mut c, &hits);
        c.submit(|c| c.call_list(7));
        c.end_list().unwrap();
        c.call_list(7).unwrap();
        assert_eq!(hits.load(Ordering::Relaxed), MAX_LIST_NESTING);
        assert_eq!(c.lists.nesting, 0);
        assert_eq!(c.error, None);
    }

    #[test]
    fn deleting_a_list_while_it_runs_finishes_it() {
        let mut c = context();
        let hits = Arc::new(AtomicU32::new(0));
        c.new_list(3, ListMode::Compile).unwrap();
        c.submit(|c| c.delete_lists(3, 1));
        counter(&mut c, &hits);
        c.end_list().unwrap();
        c.call_list(3).unwrap();
        assert_eq!(hits.load(Ordering::Relaxed), 1);
        assert!(!c.lists.is_list(3));
        c.call_list(3).unwrap();
        assert_eq!(hits.load(Ordering::Relaxed), 1);
    }

    #[test]
    fn errors_of_compiled_commands_surface_when_the_list_runs() {
        let mut c = context();
        c.new_list(1, ListMode::Compile).unwrap();
        c.submit(|_| Err(GlError::InvalidEnum));
        c.end_list().unwrap();
        assert_eq!(c.error, None);
        c.call_list(1).unwrap();
        assert_eq!(c.error, Some(GlError::InvalidEnum));
    }
}
