//! fork() while another thread is inside an fmi2 call: the child must be able to use the
//! library. The instance registry's lock was a global mutex held during every lookup; a child
//! forked while another thread held it inherited it locked, with no thread to unlock it, and
//! hung on its first fmi2 call. (Alone in its test binary: the children copy this process.)

use crate::fmu_host;

use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::ModelKind;
use fmu_host::{Api, Host, cdylib_path};
use std::ptr::null;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

#[cfg(target_os = "linux")]
#[test]
fn a_child_forked_during_another_threads_fmi2_calls_can_call_the_library() {
    let api = Api::load(&cdylib_path());
    // Many live instances make each lookup long (a linear scan held the lock for ~10 µs),
    // so that a fork lands inside one nearly every time.
    let hosts: Vec<Host> = (0..20_000)
        .map(|i| Host::new(&api, ModelKind::RollingBearing, &format!("i{i}")))
        .collect();
    let busy = hosts[0].c as usize;
    let probe = hosts[1].c as usize;
    let stop = AtomicBool::new(false);
    let set_debug_logging = api.fmi2SetDebugLogging;
    std::thread::scope(|s| {
        s.spawn(|| {
            while !stop.load(Ordering::Relaxed) {
                // An OK call: no logging, only the lookup and the state check.
                unsafe { set_debug_logging(busy as fmi2Component, fmi2False, 0, null()) };
            }
        });
        std::thread::sleep(Duration::from_millis(20));
        let mut hung = 0;
        for _ in 0..40 {
            // SAFETY: the child calls only the library and _exit.
            let pid = unsafe { libc::fork() };
            assert!(pid >= 0, "fork failed");
            if pid == 0 {
                let st = unsafe { set_debug_logging(probe as fmi2Component, fmi2False, 0, null()) };
                unsafe { libc::_exit(if st == fmi2Status::fmi2OK { 0 } else { 1 }) };
            }
            let started = Instant::now();
            let mut status = 0;
            loop {
                let r = unsafe { libc::waitpid(pid, &mut status, libc::WNOHANG) };
                if r == pid {
                    assert!(
                        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
                        "the child's call failed (status {status})"
                    );
                    break;
                }
                // A call takes microseconds; seconds mean the child waits for a lock forever.
                if started.elapsed() > Duration::from_secs(5) {
                    unsafe {
                        libc::kill(pid, libc::SIGKILL);
                        libc::waitpid(pid, &mut status, 0);
                    }
                    hung += 1;
                    break;
                }
                std::thread::sleep(Duration::from_millis(1));
            }
        }
        stop.store(true, Ordering::Relaxed);
        assert_eq!(hung, 0, "children hung on the registry lock");
    });
    drop(hosts);
}
