//! Rows that survive a crash without a system call per row.
//!
//! The recorder keeps its rows in a fixed buffer ([`RowBuffer`]) and writes it to the file when it is full and when
//! the run ends. A segmentation fault (or bus error, illegal instruction, arithmetic fault, abort) in an FMU's code
//! cannot be caught, but its signal can (as can SIGTERM and SIGHUP): a handler installed for those signals writes every live buffer to its file
//! with `write(2)` — async-signal-safe — restores the handler that was there before and returns, so the fault recurs
//! and ends the process as it would have (Rust's own stack-overflow report included; `abort(3)` raises again). The buffers are registered in a
//! fixed table of slots (file descriptor, address, length as atomics; the address never changes, the length is
//! published after each row is copied in), so the handler reads nothing that moves. A recorder that finds no free
//! slot, and every recorder on a platform without these signals, writes each row as it comes.

use std::fs::File;
use std::io::Write;
use std::sync::atomic::{AtomicI32, AtomicPtr, AtomicUsize, Ordering};

/// Bytes a buffer holds before it is written out (a few thousand rows of a small system).
const CAPACITY: usize = 1 << 16;
/// Recorders that can be live at once with crash-time flushing (more run with a write per row).
const SLOTS: usize = 8;

/// One registered buffer: its file descriptor (−1: free), address and filled length.
struct Slot {
    fd: AtomicI32,
    data: AtomicPtr<u8>,
    len: AtomicUsize,
}

#[allow(clippy::declare_interior_mutable_const)] // the initialiser of the table, copied into each slot
const FREE: Slot =
    Slot { fd: AtomicI32::new(-1), data: AtomicPtr::new(std::ptr::null_mut()), len: AtomicUsize::new(0) };
static TABLE: [Slot; SLOTS] = [FREE; SLOTS];

/// A file's pending rows (module documentation).
pub struct RowBuffer {
    file: File,
    data: Box<[u8]>,
    len: usize,
    /// The registered slot, or `None`: every write goes straight to the file.
    slot: Option<usize>,
}

impl RowBuffer {
    /// A buffer for `file`, registered for crash-time flushing where a slot is free.
    pub fn new(file: File) -> Self {
        let mut data = vec![0u8; CAPACITY].into_boxed_slice();
        let slot = register(&file, data.as_mut_ptr());
        Self { file, data, len: 0, slot }
    }

    /// Write what is pending to the file.
    pub fn drain(&mut self) -> std::io::Result<()> {
        let result = self.file.write_all(&self.data[..self.len]);
        self.len = 0;
        self.publish();
        result
    }

    fn publish(&self) {
        if let Some(s) = self.slot {
            TABLE[s].len.store(self.len, Ordering::Release);
        }
    }
}

impl Write for RowBuffer {
    fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
        if self.slot.is_none() {
            return self.file.write(bytes);
        }
        if self.len + bytes.len() > self.data.len() {
            self.drain()?;
            if bytes.len() > self.data.len() {
                return self.file.write(bytes);
            }
        }
        self.data[self.len..self.len + bytes.len()].copy_from_slice(bytes);
        self.len += bytes.len();
        self.publish();
        Ok(bytes.len())
    }

    /// Nothing to do: the bytes are in the buffer, which a crash writes out (or, unregistered, in the file).
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl Drop for RowBuffer {
    fn drop(&mut self) {
        let _ = self.drain();
        if let Some(s) = self.slot {
            TABLE[s].fd.store(-1, Ordering::Release);
        }
    }
}

#[cfg(unix)]
fn register(file: &File, data: *mut u8) -> Option<usize> {
    use std::os::fd::AsRawFd;
    handler::install();
    let s = (0..SLOTS).find(|&s| TABLE[s].fd.compare_exchange(-1, -2, Ordering::AcqRel, Ordering::Acquire).is_ok())?;
    TABLE[s].len.store(0, Ordering::Release);
    TABLE[s].data.store(data, Ordering::Release);
    TABLE[s].fd.store(file.as_raw_fd(), Ordering::Release);
    Some(s)
}

#[cfg(not(unix))]
fn register(_: &File, _: *mut u8) -> Option<usize> {
    None
}

#[cfg(unix)]
#[allow(unsafe_code)]
mod handler {
    use super::{Ordering, SLOTS, TABLE};

    /// The fatal signals whose handler writes the buffers: faults (which recur when the handler returns), `abort`
    /// (which raises again by itself), and the requests to end that the master does not handle itself (SIGINT is
    /// its Ctrl-C, which stops the run cleanly), which the handler raises again.
    const SIGNALS: [libc::c_int; 7] =
        [libc::SIGSEGV, libc::SIGBUS, libc::SIGILL, libc::SIGFPE, libc::SIGABRT, libc::SIGTERM, libc::SIGHUP];

    /// The handlers in place before ours, per entry of [`SIGNALS`], restored when ours has run.
    static mut PREVIOUS: [std::mem::MaybeUninit<libc::sigaction>; 7] = [const { std::mem::MaybeUninit::uninit() }; 7];

    /// Install the handler once per process.
    pub(super) fn install() {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| {
            for (k, &signal) in SIGNALS.iter().enumerate() {
                // SAFETY: `action` is fully initialised (zeroed, then its handler, flags and mask set) before
                // sigaction reads it; PREVIOUS[k] is written only here, inside `call_once`, before any handler of
                // ours can run (it is installed by this very call), and read only by that handler afterwards.
                unsafe {
                    let mut action: libc::sigaction = std::mem::zeroed();
                    action.sa_sigaction = on_fatal_signal as *const () as usize;
                    // On the alternate stack Rust's runtime sets up, so that a stack overflow reaches it too.
                    action.sa_flags = libc::SA_SIGINFO | libc::SA_ONSTACK;
                    libc::sigemptyset(&mut action.sa_mask);
                    let previous = &raw mut PREVIOUS[k];
                    libc::sigaction(signal, &action, (*previous).as_mut_ptr());
                }
            }
        });
    }

    /// Write every registered buffer to its file, restore the previous handler of `signal` and return: the faulting
    /// instruction runs again and faults under that handler (`abort(3)` raises its signal again by itself; a
    /// SIGTERM or SIGHUP is raised again here).
    extern "C" fn on_fatal_signal(signal: libc::c_int, _: *mut libc::siginfo_t, _: *mut libc::c_void) {
        for slot in &TABLE[..SLOTS] {
            let fd = slot.fd.load(Ordering::Acquire);
            if fd < 0 {
                continue;
            }
            let (data, len) = (slot.data.load(Ordering::Acquire), slot.len.load(Ordering::Acquire));
            let mut done = 0;
            while done < len {
                // SAFETY: `data` points to a live buffer of at least `len` bytes: a slot's address is stored before
                // its descriptor, its length only ever counts bytes already copied in, and the slot is freed (fd −1)
                // before the buffer is. write(2) is async-signal-safe.
                let n = unsafe { libc::write(fd, data.add(done).cast(), len - done) };
                if n <= 0 {
                    break;
                }
                done += n as usize;
            }
        }
        if let Some(k) = SIGNALS.iter().position(|&s| s == signal) {
            // SAFETY: PREVIOUS[k] was initialised by sigaction in `install` before this handler could run; restoring
            // it with sigaction is async-signal-safe.
            unsafe {
                let previous = &raw const PREVIOUS[k];
                libc::sigaction(signal, (*previous).as_ptr(), std::ptr::null_mut());
            }
        }
        if signal == libc::SIGTERM || signal == libc::SIGHUP {
            // SAFETY: raise(3) is async-signal-safe; the signal now has its previous action.
            unsafe { libc::raise(signal) };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows reach the file at the end and when the buffer fills, in order; a buffer that cannot register writes
    /// straight through.
    #[test]
    fn rows_reach_the_file_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("rows.csv");
        let mut b = RowBuffer::new(File::create(&path).unwrap());
        let row = b"0.0001,1.5\n";
        let rows = 2 * CAPACITY / row.len() + 3;
        for _ in 0..rows {
            b.write_all(row).unwrap();
        }
        assert!(std::fs::metadata(&path).unwrap().len() > 0, "full buffers were written");
        drop(b);
        let text = std::fs::read(&path).unwrap();
        assert_eq!(text.len(), rows * row.len());
        assert!(text.chunks(row.len()).all(|c| c == row));
    }
}
