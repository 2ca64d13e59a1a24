//! Messages to the host's logger: pre-formatted, '%' escaped (hosts hand the message to a
//! printf-like function as the format string), bounded in length, categorised as declared in the
//! model description's LogCategories.

use super::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::ffi::CString;

/// Longest message text handed to the host, in bytes after escaping (fmpy formats into 2048 bytes).
pub const MAX_MESSAGE_BYTES: usize = 1000;

/// A log category: its name in the model description and what it covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Category {
    /// The name a host passes to fmi2SetDebugLogging and sees as the message's category.
    pub name: &'static str,
    /// The `description` of its `<Category>` in modelDescription.xml.
    pub description: &'static str,
}

/// Informational messages (fmi2OK): only with debug logging on.
pub const LOG_EVENTS: Category = Category {
    name: "logEvents",
    description: "informational messages: initialization results, resets",
};
/// Messages of calls that return fmi2Warning (or fmi2Discard).
pub const LOG_STATUS_WARNING: Category = Category {
    name: "logStatusWarning",
    description: "messages of calls that return fmi2Warning",
};
/// Messages of calls that return fmi2Error.
pub const LOG_STATUS_ERROR: Category = Category {
    name: "logStatusError",
    description: "messages of calls that return fmi2Error",
};
/// Messages of calls that return fmi2Fatal.
pub const LOG_STATUS_FATAL: Category = Category {
    name: "logStatusFatal",
    description: "messages of calls that return fmi2Fatal",
};

/// Every category, in the order of the model description.
pub const CATEGORIES: [Category; 4] = [
    LOG_EVENTS,
    LOG_STATUS_WARNING,
    LOG_STATUS_ERROR,
    LOG_STATUS_FATAL,
];

/// The category a message of the given status belongs to.
pub fn category_of(status: fmi2Status) -> Category {
    match status {
        fmi2Status::fmi2OK | fmi2Status::fmi2Pending => LOG_EVENTS,
        fmi2Status::fmi2Warning | fmi2Status::fmi2Discard => LOG_STATUS_WARNING,
        fmi2Status::fmi2Error => LOG_STATUS_ERROR,
        fmi2Status::fmi2Fatal => LOG_STATUS_FATAL,
    }
}

/// Turns a message into the bytes handed to the host: NUL bytes replaced, '%' doubled, cut at
/// [`MAX_MESSAGE_BYTES`] on a character boundary (never between the two halves of a "%%").
pub fn escape_message(message: &str) -> CString {
    const ELLIPSIS: &str = " [...]";
    let mut out = String::with_capacity(message.len().min(MAX_MESSAGE_BYTES) + 8);
    for ch in message.chars() {
        let piece: &str = match ch {
            '%' => "%%",
            '\0' => "?",
            _ => {
                let mut buf = [0u8; 4];
                let s = ch.encode_utf8(&mut buf);
                if out.len() + s.len() > MAX_MESSAGE_BYTES - ELLIPSIS.len() {
                    out.push_str(ELLIPSIS);
                    break;
                }
                out.push_str(s);
                continue;
            }
        };
        if out.len() + piece.len() > MAX_MESSAGE_BYTES - ELLIPSIS.len() {
            out.push_str(ELLIPSIS);
            break;
        }
        out.push_str(piece);
    }
    CString::new(out).unwrap_or_default()
}

/// The logger of one instance.
pub struct Logger {
    callback: Option<fmi2CallbackLogger>,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    /// Debug logging switched on (fmi2Instantiate's loggingOn, fmi2SetDebugLogging).
    debug: bool,
    /// Per category (indices into [`CATEGORIES`]): not switched off by fmi2SetDebugLogging.
    enabled: [bool; CATEGORIES.len()],
}

impl Logger {
    /// The logger of one instance: the host's callback (`None`: messages are dropped) and
    /// environment, the instance name as messages carry it, and fmi2Instantiate's loggingOn.
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        debug: bool,
    ) -> Logger {
        Logger {
            callback,
            environment,
            // passed as an argument, not as the format: NUL-safe, '%' kept
            instance_name: CString::new(instance_name.replace('\0', "?")).unwrap_or_default(),
            debug,
            enabled: [true; CATEGORIES.len()],
        }
    }

    /// fmi2SetDebugLogging: `categories` empty means all of them; an unknown name is an error.
    /// With categories, `on` switches exactly those on or off (FMI 2.0 §2.1.5: "otherwise it is
    /// disabled"), whether or not debug logging was on: `(false, ["logStatusError"])` silences
    /// the error messages. Without categories, `on` switches debug logging as a whole and
    /// re-enables every category.
    pub fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[&str],
    ) -> Result<(), UnknownCategory> {
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            match CATEGORIES.iter().position(|c| c.name == *name) {
                Some(i) => indices.push(i),
                None => {
                    return Err(UnknownCategory {
                        name: name.to_string(),
                    });
                }
            }
        }
        if indices.is_empty() {
            self.debug = on;
            self.enabled = [true; CATEGORIES.len()];
        } else {
            if on {
                self.debug = true;
            }
            for i in indices {
                self.enabled[i] = on;
            }
        }
        Ok(())
    }

    /// Whether a message of this status reaches the host. Warnings, errors and fatal errors do
    /// unless their category was switched off; informational messages only with debug logging
    /// on and their category not switched off.
    pub fn wants(&self, status: fmi2Status) -> bool {
        let cat = category_of(status);
        let i = CATEGORIES.iter().position(|c| *c == cat).unwrap_or(0);
        if cat == LOG_EVENTS {
            self.debug && self.enabled[i]
        } else {
            self.enabled[i]
        }
    }

    /// Hands `message` (escaped and bounded by [`escape_message`]) to the host under the
    /// category of `status`, if there is a callback and [`Logger::wants`] it.
    pub fn log(&self, status: fmi2Status, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        if !self.wants(status) {
            return;
        }
        let category = escape_message(category_of(status).name);
        let text = escape_message(message);
        // SAFETY: the host gave us this callback for exactly this call signature; every string is
        // NUL-terminated and outlives the call; the message contains no conversion specifiers.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

/// A log category fmi2SetDebugLogging (or fmi3SetDebugLogging) was given that this FMU does not
/// have; `Display` lists the ones it has.
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownCategory {
    /// The name as given.
    pub name: String,
}

impl std::fmt::Display for UnknownCategory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let known: Vec<&str> = CATEGORIES.iter().map(|c| c.name).collect();
        write!(
            f,
            "unknown log category \"{}\" (known: {})",
            self.name,
            known.join(", ")
        )
    }
}

impl std::error::Error for UnknownCategory {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percent_is_doubled_and_nul_replaced() {
        assert_eq!(
            escape_message("50% of %s\0x").to_str().unwrap(),
            "50%% of %%s?x"
        );
    }

    #[test]
    fn long_messages_are_cut_on_a_character_boundary() {
        let long = "é%".repeat(2000);
        let s = escape_message(&long);
        let s = s.to_str().unwrap();
        assert!(s.len() <= MAX_MESSAGE_BYTES, "{}", s.len());
        assert!(s.ends_with(" [...]"));
        // never a lone '%' at the cut
        let body = s.trim_end_matches(" [...]");
        assert_eq!(body.matches('%').count() % 2, 0);
    }

    #[test]
    fn unknown_category_is_rejected_and_empty_list_means_all() {
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", false);
        assert_eq!(
            l.set_debug_logging(true, &["nope"]),
            Err(UnknownCategory {
                name: "nope".into()
            })
        );
        assert!(!l.wants(fmi2Status::fmi2OK));
        assert!(l.wants(fmi2Status::fmi2Error));
        l.set_debug_logging(true, &[]).unwrap();
        assert!(l.wants(fmi2Status::fmi2OK));
        l.set_debug_logging(true, &["logStatusError"]).unwrap();
        l.set_debug_logging(false, &["logEvents"]).unwrap();
        assert!(!l.wants(fmi2Status::fmi2OK));
        assert!(l.wants(fmi2Status::fmi2Error));
    }

    #[test]
    fn a_category_switched_off_with_logging_off_is_silenced() {
        // fmi2SetDebugLogging(c, fmi2False, 1, {"logStatusError"}) returned OK, but errors were
        // still logged: with debug logging off every status category counted as on.
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", false);
        l.set_debug_logging(false, &["logStatusError"]).unwrap();
        assert!(!l.wants(fmi2Status::fmi2Error));
        assert!(l.wants(fmi2Status::fmi2Warning), "only that category");
        assert!(l.wants(fmi2Status::fmi2Fatal), "only that category");
        l.set_debug_logging(true, &["logStatusError"]).unwrap();
        assert!(l.wants(fmi2Status::fmi2Error), "switched on again");
        l.set_debug_logging(false, &["logStatusError"]).unwrap();
        l.set_debug_logging(false, &[]).unwrap();
        assert!(
            l.wants(fmi2Status::fmi2Error),
            "no categories: all of them again"
        );
    }
}
