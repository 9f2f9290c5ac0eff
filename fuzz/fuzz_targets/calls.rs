//! The coverage-guided fuzz target: libFuzzer's input bytes, read as the fuzzer's choices (which
//! call, which arguments), drive the same calls as the seeded test tests/fuzz_abi.rs, GLUT's
//! windows, callbacks and main loop included, on a fresh context for each input (the input's
//! windows are destroyed after it), followed by the same checks: no panic caught at the C boundary, a
//! sound depth buffer, no write past a selection or feedback buffer, and a clean draw after
//! resetting the state that gives exactly the pixels of a fresh context. A failed check panics,
//! which libFuzzer reports as a crash with the input that caused it.

#![no_main]
#![allow(dead_code)]

include!("../../tests/fuzz/calls.rs");

/// Enough calls an input to reach deep state, few enough that an input runs in milliseconds.
const MAX_CALLS: u64 = 3000;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let mut fz = Fuzzer::new(Rng::from_bytes(data), Arc::new(AtomicU64::new(0)));
    fz.start(Reach::Windows);
    let expected = clean_draw();
    let panics_before = caught_panics();
    while !fz.rng.exhausted() && fz.calls < MAX_CALLS {
        fz.one_call();
    }
    fz.come_home();
    assert_eq!(caught_panics(), panics_before, "a panic was caught at the C boundary, {}", fz.context());
    assert!(depth_buffer_is_sound(), "a depth value beyond 24 bits, {}", fz.context());
    fz.check_render_buffer();
    reset_state();
    let frame = clean_draw();
    assert_eq!(glGetError(), GL_NO_ERROR, "the clean draw recorded an error, {}", fz.context());
    assert!(frame == expected, "the clean draw differs from a fresh context's, {}", fz.context());
    fz.finish();
});
