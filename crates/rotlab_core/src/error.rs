//! The error type of fallible rotation constructors.

use std::fmt;

/// Why an input could not be turned into a rotation (or a convention).
///
/// The [`Display`](fmt::Display) text is a complete, human-readable sentence
/// fragment such as `zero quaternion has no direction`; the app shows it as is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RotationError {
    message: String,
}

impl RotationError {
    /// An error with the given message.
    pub(crate) fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
        }
    }

    /// The human-readable message (the same text as `Display`).
    #[must_use]
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for RotationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for RotationError {}

/// `x` rounded to `digits` significant digits and printed without trailing
/// zeros: `-1.0` → `-1`, `-0.99812` → `-0.998`.
pub(crate) fn format_significant(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let rounded: f64 = format!("{:.*e}", digits.saturating_sub(1), x)
        .parse()
        .unwrap_or(x);
    let magnitude = rounded.abs();
    if rounded == 0.0 || (1e-4..1e6).contains(&magnitude) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}

/// A user-supplied string shortened to at most 40 characters for quoting in a
/// message.
pub(crate) fn quoted(s: &str) -> String {
    const MAX: usize = 40;
    if s.chars().count() <= MAX {
        format!("'{s}'")
    } else {
        let head: String = s.chars().take(MAX).collect();
        format!("'{head}…'")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(format_significant(-1.0, 3), "-1");
        assert_eq!(format_significant(-0.998_12, 3), "-0.998");
        assert_eq!(format_significant(1.234_56e-7, 3), "1.23e-7");
        assert_eq!(format_significant(0.0, 3), "0");
    }

    #[test]
    fn quoting_truncates_by_characters() {
        assert_eq!(quoted("abc"), "'abc'");
        let long = "é".repeat(50);
        assert_eq!(quoted(&long).chars().count(), 43);
    }
}
