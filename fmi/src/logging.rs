//! Messages to the importer's logger, by category. The message is always passed as the
//! argument of a "%s" format, never as the format itself, and is formatted into a buffer the
//! logger keeps: once that has grown to the longest message, logging allocates nothing.

use std::cell::{Cell, RefCell};
use std::ffi::{CStr, CString};
use std::fmt;

use crate::state::Status;

/// Where the messages go: the importer's logger callback of one FMI version.
pub trait Sink {
    /// Sends one finished message (NUL-terminated, formatted).
    fn send(&self, instance: &CStr, status: Status, category: &CStr, text: &CStr);
    /// Whether the text must start with the instance's name (the callback has no argument
    /// for it, as FMI 3.0's logMessage).
    fn name_in_text(&self) -> bool {
        false
    }
}

/// The log categories (declared in the model description, chosen by fmi2SetDebugLogging or
/// fmi3SetDebugLogging).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Events inside a step: release from the stop, tube exit",
    ),
    ("logCalls", "Every call of the FMI API that succeeds"),
    ("logStatusWarning", "Calls that return a warning"),
    (
        "logStatusDiscard",
        "Calls that are discarded (steps cut short, trial states refused), with the reason",
    ),
    (
        "logStatusError",
        "Calls that fail with an error, with the reason",
    ),
    ("logStatusFatal", "Calls that fail fatally"),
];
pub const LOG_EVENTS: usize = 0;
pub const LOG_CALLS: usize = 1;
pub const LOG_WARNING: usize = 2;
pub const LOG_DISCARD: usize = 3;
pub const LOG_ERROR: usize = 4;
pub const LOG_FATAL: usize = 5;

/// The names of LOG_CATEGORIES as C strings, in the same order.
const CATEGORY_NAMES: [&CStr; 6] = [
    c"logEvents",
    c"logCalls",
    c"logStatusWarning",
    c"logStatusDiscard",
    c"logStatusError",
    c"logStatusFatal",
];

/// The first capacity of the message buffer: every message of a step or a Get/Set fits.
const TEXT_CAPACITY: usize = 512;

/// A `fmt::Write` into a C string being built: a NUL in the text is written as `\0`.
struct CText<'a>(&'a mut Vec<u8>);

impl fmt::Write for CText<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for (i, part) in s.split('\0').enumerate() {
            if i > 0 {
                self.0.extend_from_slice(b"\\0");
            }
            self.0.extend_from_slice(part.as_bytes());
        }
        Ok(())
    }
}

/// The importer's logger, this instance's name and enabled categories, and the buffer the
/// messages are formatted into.
pub struct Logger {
    sink: Box<dyn Sink>,
    name: CString,
    enabled: Cell<u8>,
    text: RefCell<Vec<u8>>,
}

impl Logger {
    /// With `logging_on` every category is enabled; otherwise only the status categories
    /// (errors always reach the importer unless it switches them off explicitly).
    pub(crate) fn new(sink: Box<dyn Sink>, name: CString, logging_on: bool) -> Self {
        let l = Self {
            sink,
            name,
            enabled: Cell::new(0),
            text: RefCell::new(Vec::with_capacity(TEXT_CAPACITY)),
        };
        l.enable_all(logging_on);
        l
    }

    fn enable_all(&self, on: bool) {
        self.enabled.set(if on {
            (1 << LOG_CATEGORIES.len()) - 1
        } else {
            (1 << LOG_WARNING) | (1 << LOG_DISCARD) | (1 << LOG_ERROR) | (1 << LOG_FATAL)
        });
    }

    pub fn name(&self) -> &str {
        self.name.to_str().unwrap_or("?")
    }

    pub fn enabled(&self, category: usize) -> bool {
        self.enabled.get() & (1 << category) != 0
    }

    /// SetDebugLogging: no categories means all of them.
    pub fn set(&self, on: bool, categories: &[&str]) -> Result<(), String> {
        if categories.is_empty() {
            self.enable_all(on);
            return Ok(());
        }
        let mut bits = self.enabled.get();
        for c in categories {
            let i = LOG_CATEGORIES
                .iter()
                .position(|(n, _)| n == c)
                .ok_or_else(|| {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.0).collect();
                    format!("unknown log category \"{c}\" (known: {})", known.join(", "))
                })?;
            if on {
                bits |= 1 << i;
            } else {
                bits &= !(1 << i);
            }
        }
        self.enabled.set(bits);
        Ok(())
    }

    /// Sends `message` in `category` if that category is enabled. Formats it into the
    /// logger's buffer (a fresh one only if the importer's logger calls back into the FMU
    /// while it is in use).
    #[inline]
    pub fn log(&self, status: Status, category: usize, message: fmt::Arguments<'_>) {
        if self.enabled(category) {
            self.log_enabled(status, category, message);
        }
    }

    #[inline(never)]
    fn log_enabled(&self, status: Status, category: usize, message: fmt::Arguments<'_>) {
        match self.text.try_borrow_mut() {
            Ok(mut text) => self.send(&mut text, status, category, message),
            Err(_) => self.send(&mut Vec::new(), status, category, message),
        }
    }

    fn send(
        &self,
        text: &mut Vec<u8>,
        status: Status,
        category: usize,
        message: fmt::Arguments<'_>,
    ) {
        text.clear();
        if self.sink.name_in_text() {
            text.extend_from_slice(self.name.to_bytes());
            text.extend_from_slice(b": ");
        }
        // An error can only come from a Display impl of an argument: the text so far is sent.
        let _ = fmt::write(&mut CText(text), message);
        text.push(0);
        let text = CStr::from_bytes_with_nul(text).unwrap_or(c"(message with a NUL)");
        self.sink
            .send(&self.name, status, CATEGORY_NAMES[category], text);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_c_names_are_the_categories() {
        assert_eq!(CATEGORY_NAMES.len(), LOG_CATEGORIES.len());
        for (c, (name, _)) in CATEGORY_NAMES.iter().zip(LOG_CATEGORIES) {
            assert_eq!(c.to_str(), Ok(*name));
        }
    }

    #[test]
    fn text_escapes_nul() {
        let mut v = Vec::new();
        fmt::write(&mut CText(&mut v), format_args!("a\0b{}", "\0")).unwrap();
        assert_eq!(v, b"a\\0b\\0");
    }
}
