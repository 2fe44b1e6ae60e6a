//! The one error type of the core: fallible constructors, conventions, text
//! and alignment.

use std::fmt;

/// Why an input could not be turned into a rotation (or a convention), or a
/// piece of text could not be read, or vector pairs determine no rotation.
///
/// The [`Display`](fmt::Display) text is a complete, human-readable sentence
/// fragment such as `zero quaternion has no direction`; the app shows it as is.
/// [`RotationError::kind`] says which sort of input was wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RotationError {
    kind: ErrorKind,
    message: String,
}

/// Which sort of input a [`RotationError`] is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ErrorKind {
    /// A number, vector, quaternion, matrix or convention name that gives no
    /// rotation (also when it came from text: `q: zero quaternion has no
    /// direction`).
    Value,
    /// Text that could not be read: not a number, the wrong count, a repeated
    /// or missing key.
    Text,
    /// Vector pairs from which [`align_vectors`](crate::align::align_vectors)
    /// can determine no rotation.
    Alignment,
}

impl RotationError {
    /// A [`ErrorKind::Value`] error with the given message.
    pub(crate) fn value(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Value, message)
    }

    /// A [`ErrorKind::Text`] error with the given message.
    pub(crate) fn text(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Text, message)
    }

    /// A [`ErrorKind::Alignment`] error with the given message.
    pub(crate) fn alignment(message: impl Into<String>) -> Self {
        Self::new(ErrorKind::Alignment, message)
    }

    fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Self {
            kind,
            message: message.into(),
        }
    }

    /// The same error, its message prefixed with the fragment key it is
    /// about: `q: expected 4 numbers, got 3`.
    pub(crate) fn in_key(self, key: &str) -> Self {
        Self {
            kind: self.kind,
            message: format!("{key}: {}", self.message),
        }
    }

    /// Which sort of input was wrong.
    ///
    /// ```
    /// use rotlab_core::{ErrorKind, Rotation, text};
    /// let zero = Rotation::from_quat_wxyz([0.0; 4]).unwrap_err();
    /// assert_eq!(zero.kind(), ErrorKind::Value);
    /// let short = text::parse_fragment("q=1,0,0").unwrap_err();
    /// assert_eq!(short.kind(), ErrorKind::Text);
    /// ```
    #[must_use]
    pub fn kind(&self) -> ErrorKind {
        self.kind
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
