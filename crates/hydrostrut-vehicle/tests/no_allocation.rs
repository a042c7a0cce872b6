//! The run loop allocates nothing per step: a counting global allocator watches whole runs of
//! the quarter car on the full strut (passive, skyhook with force tracking, the switch) and
//! requires the allocations of a run not to grow with its length.

mod common;

use hydrostrut_vehicle::config::VehicleConfig;
use hydrostrut_vehicle::control::ControllerKind;
use hydrostrut_vehicle::run::{run, RunOptions, Signal};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_run_allocates_the_same_however_long_it_is() {
    let signal = Signal::new(vec![0.0, 1.0, 1.1, 2.0], vec![0.0, 0.0, 5.0, 5.0], "test").unwrap();
    for kind in [
        ControllerKind::Passive,
        ControllerKind::Skyhook,
        ControllerKind::Switch,
    ] {
        // (class B: in handling mode the 1.2 A valve would cavitate in rebound on class C)
        let mut vehicle = VehicleConfig::default();
        vehicle.controller.kind = kind;
        let car = common::car(&vehicle, 1e-3);
        let road = common::iso_road('B', 20.0, 4.0, 5);
        let count = |duration_s: f64| {
            let opt = RunOptions {
                duration_s,
                settle_s: 0.5,
                metrics_from_s: 0.0,
            };
            let before = ALLOCATIONS.load(Ordering::SeqCst);
            run(
                &car,
                |t| road.at(t),
                vehicle.controller,
                Some(&signal),
                opt,
                |_| true,
            )
            .unwrap();
            ALLOCATIONS.load(Ordering::SeqCst) - before
        };
        let (short, long) = (count(0.5), count(3.5));
        assert_eq!(
            short, long,
            "{kind:?}: {short} allocations over 0.5 s, {long} over 3.5 s"
        );
    }
}
