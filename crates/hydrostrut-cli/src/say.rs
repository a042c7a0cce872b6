//! Messages to standard output that never stop the work: once the reader of a pipe has gone
//! (`hydrostrut vehicle run ... | head -3`), the rest of the messages are dropped and the
//! command goes on to write its files and exit 0, as ripgrep does with a closed pipe. Any
//! other failure to print is dropped too: the files, not the messages, are the result.

use std::io::Write;
use std::sync::atomic::{AtomicBool, Ordering};

static CLOSED: AtomicBool = AtomicBool::new(false);

/// Writes `args` and a newline (`newline`) to standard output, unless it has been closed.
pub fn write(args: std::fmt::Arguments, newline: bool) {
    if CLOSED.load(Ordering::Relaxed) {
        return;
    }
    let mut out = std::io::stdout().lock();
    let r = out
        .write_fmt(args)
        .and_then(|()| {
            if newline {
                out.write_all(b"\n")
            } else {
                Ok(())
            }
        })
        .and_then(|()| out.flush());
    if r.is_err() {
        CLOSED.store(true, Ordering::Relaxed);
    }
}

/// `println!` that a closed standard output does not stop.
macro_rules! say {
    () => { $crate::say::write(format_args!(""), true) };
    ($($t:tt)*) => { $crate::say::write(format_args!($($t)*), true) };
}

/// `print!` that a closed standard output does not stop.
macro_rules! say_part {
    ($($t:tt)*) => { $crate::say::write(format_args!($($t)*), false) };
}
