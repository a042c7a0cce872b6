//! The hot step allocates nothing on the heap: a counting global allocator watches every step
//! of the benchmark scenario for the single strut and the full strut with both flow-split
//! methods (and a run through a blocked valve and back).

use hydrostrut::config::Layout;
use hydrostrut::strut::{SplitMethod, StrutInput, StrutModel};
use hydrostrut_lab::bench::{inputs, strut, DT_S};
use std::alloc::{GlobalAlloc, Layout as AllocLayout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: AllocLayout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: AllocLayout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: AllocLayout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn steps_allocate_nothing() {
    for (layout, method) in [
        (Layout::Single, SplitMethod::Brent),
        (Layout::Full, SplitMethod::Brent),
        (Layout::Full, SplitMethod::Paper),
    ] {
        let s = strut(layout, method);
        let mut inp = inputs(&s, 3000);
        // block valve 2 for a while and open it again (every path of the step)
        if layout == Layout::Full {
            for input in &mut inp[1000..1500] {
                input.current_2_a = 0.0;
            }
            // then every valve blocked at rest, and open again
            let rest = StrutInput {
                displacement_m: inp[1700].displacement_m,
                velocity_m_s: 0.0,
                ..inp[1700]
            };
            for input in &mut inp[1700..2000] {
                *input = StrutInput {
                    current_1_a: 1.5,
                    current_2_a: 0.0,
                    ..rest
                };
            }
            for input in &mut inp[2000..2200] {
                *input = rest;
            }
        }
        let (mut state, _) = s.start(0.0, &inp[0]).unwrap();
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        let mut sum = 0.0;
        for input in &inp[1..] {
            sum += s.step(&mut state, DT_S, input).unwrap().force_n;
        }
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert!(sum.is_finite());
        assert_eq!(
            after - before,
            0,
            "{layout:?} {method:?}: {} allocations in 3000 steps",
            after - before
        );
    }
}
