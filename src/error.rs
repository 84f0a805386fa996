//! One error type for the whole framework: every failure a user can cause or meet ends as one
//! line on stderr and an exit code, never as a panic.

use std::fmt;

/// What went wrong, and whose fault it is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// The command line asked for something impossible (exit 2, like clap's own errors).
    Usage(String),
    /// Something failed while running: the device, a file, the shader (exit 1).
    Runtime(String),
    /// Nothing failed, but the answer is no: an exercise's check said "not yet", already printed
    /// as a result (exit 1, and no "error:").
    NotYet,
}

impl Error {
    pub fn usage(message: impl Into<String>) -> Self {
        Error::Usage(message.into())
    }

    pub fn runtime(message: impl Into<String>) -> Self {
        Error::Runtime(message.into())
    }

    /// The process exit code: 2 for usage errors, 1 for the rest.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Usage(_) => 2,
            Error::Runtime(_) | Error::NotYet => 1,
        }
    }

    pub fn message(&self) -> &str {
        match self {
            Error::Usage(m) | Error::Runtime(m) => m,
            Error::NotYet => "not yet",
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for Error {}

pub type Result<T, E = Error> = std::result::Result<T, E>;
