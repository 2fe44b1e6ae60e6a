//! Throws a million arbitrary strings at every text parser (the series parser included) and
//! counts panics.
//!
//! `cargo run --release -p rotlab_core --example fuzz_parsers [cases] [seed]`
//!
//! The strings mix fragment-like text (keys, digits, separators, percent
//! escapes) with arbitrary Unicode. Under the release profile's
//! `panic = "abort"` a panic ends the run at once, which also counts as a
//! failure; in a dev build each panic is caught and counted.

use std::panic;

use rotlab_core::text::{QuatOrder, parse_fragment, parse_matrix, parse_numbers, parse_quaternion};
use rotlab_core::{EulerConvention, SplitMix64};

const PIECES: &[&str] = &[
    "\n",
    "\t",
    "{\"t\":",
    "[",
    "]",
    "}",
    "time_ms,qx,qy,qz,qw\n",
    "roll_deg",
    "r11",
    ";",
    "q=",
    "m=",
    "euler=",
    "axis=",
    "angle=",
    "conv=",
    "lab=",
    "&",
    "#",
    "=",
    ",",
    ";",
    " ",
    "%2C",
    "%20",
    "%",
    "%zz",
    "[",
    "]",
    "(",
    ")",
    "{",
    "}",
    "np.array(",
    "array(",
    "dtype=float",
    "1",
    "0",
    "-1",
    "0.5",
    "1e308",
    "1e309",
    "-0",
    "nan",
    "inf",
    "e",
    ".",
    "+",
    "xyz",
    "ZYX",
    "xYz",
    "zxz",
    "é",
    "\u{0}",
    "\u{FFFF}",
    "𝛼",
];

fn arbitrary_string(rng: &mut SplitMix64) -> String {
    let parts = (rng.next_u64() % 24) as usize;
    let mut s = String::new();
    for _ in 0..parts {
        if rng.next_u64().is_multiple_of(4) {
            let code = (rng.next_u64() % 0x11_0000) as u32;
            s.push(char::from_u32(code).unwrap_or('\u{FFFD}'));
        } else {
            s.push_str(PIECES[(rng.next_u64() % PIECES.len() as u64) as usize]);
        }
    }
    s
}

fn exercise(s: &str) {
    let _ = parse_fragment(s);
    let _ = parse_numbers(s);
    let _ = parse_quaternion(s, QuatOrder::Wxyz);
    let _ = parse_quaternion(s, QuatOrder::Xyzw);
    let _ = parse_matrix(s);
    let _ = EulerConvention::parse(s);
    let _ = rotlab_core::series::parse(s, None);
}

fn main() {
    let mut args = std::env::args().skip(1);
    let cases: u64 = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let seed: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0x5EED);
    panic::set_hook(Box::new(|_| {}));
    let mut rng = SplitMix64::new(seed);
    let mut failures = 0u64;
    for _ in 0..cases {
        let s = arbitrary_string(&mut rng);
        if panic::catch_unwind(|| exercise(&s)).is_err() {
            failures += 1;
            if failures <= 10 {
                eprintln!("panicked on {s:?}");
            }
        }
    }
    println!("fuzz_parsers: {cases} cases run, {failures} failures (seed {seed})");
    if failures > 0 {
        std::process::exit(1);
    }
}
