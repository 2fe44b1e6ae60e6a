//! Writing a series back as CSV: `t_s,w,x,y,z`, every number with all its digits (Rust's
//! shortest round-trip form), so that [`super::parse()`] reads back exactly the same series.

use std::fmt::Write as _;

use super::Series;

/// The CSV text of `series`: a header `t_s,w,x,y,z` (seconds; quaternion scalar first, rotlab's
/// order), then one row per sample.
///
/// ```
/// use rotlab_core::series::{export::to_csv, parse, Series};
/// use rotlab_core::DQuat;
/// let s = Series {
///     time: vec![0.0, 0.1],
///     quats: vec![DQuat::IDENTITY, DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9).normalize()],
/// };
/// let text = to_csv(&s);
/// assert!(text.starts_with("t_s,w,x,y,z\n0,1,0,0,0\n"));
/// assert_eq!(parse(&text, None)?.series, s); // bit for bit
/// # Ok::<(), String>(())
/// ```
#[must_use]
pub fn to_csv(series: &Series) -> String {
    let mut out = String::with_capacity(16 + series.len() * 96);
    out.push_str("t_s,w,x,y,z\n");
    for (t, q) in series.time.iter().zip(&series.quats) {
        // Writing into a String cannot fail.
        let _ = writeln!(out, "{t},{},{},{},{}", q.w, q.x, q.y, q.z);
    }
    out
}
