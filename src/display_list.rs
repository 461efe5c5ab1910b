//! Display lists.
//!
//! Every GL command that may be compiled is a closure over its decoded
//! arguments, built once by its C entry point (see `ffi`). Executing a command
//! calls the closure; compiling stores it. So the same code serves immediate
//! mode and display lists, and an argument error surfaces when the list runs,
//! as the spec says.

use std::collections::HashMap;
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
    lists: HashMap<u32, Arc<Vec<Command>>>,
    /// Names handed out by glGenLists but not yet defined.
    reserved: std::collections::HashSet<u32>,
    compiling: Option<Compiling>,
    /// glListBase.
    pub base: u32,
    nesting: u32,
}

impl DisplayLists {
    pub fn is_compiling(&self) -> bool {
        self.compiling.is_some()
    }

    /// GL_LIST_INDEX and GL_LIST_MODE.
    pub fn compiling_list(&self) -> Option<(u32, ListMode)> {
        self.compiling.as_ref().map(|c| (c.name, c.mode))
    }

    pub fn is_list(&self, name: u32) -> bool {
        self.lists.contains_key(&name)
    }

    fn in_use(&self, name: u32) -> bool {
        self.lists.contains_key(&name) || self.reserved.contains(&name)
    }
}

impl Context {
    /// Executes `command` now, records it in the list being compiled, or both.
    pub fn submit<F>(&mut self, command: F)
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

    /// glGenLists: `range` consecutive unused names; 0 when impossible.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.state_change()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        if range == 0 {
            return Ok(0);
        }
        let range = range as u32;
        let mut first = 1u32;
        loop {
            let Some(last) = first.checked_add(range - 1) else {
                return Ok(0);
            };
            match (first..=last).find(|n| self.lists.in_use(*n)) {
                None => break,
                Some(taken) => first = taken + 1,
            }
        }
        for n in first..first + range {
            self.lists.reserved.insert(n);
        }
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
        self.lists.reserved.remove(&compiling.name);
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
        let end = first.saturating_add(range as u32);
        let doomed = |n: &u32| (first..end).contains(n);
        self.lists.lists.retain(|n, _| !doomed(n));
        self.lists.reserved.retain(|n| !doomed(n));
        Ok(())
    }
}
