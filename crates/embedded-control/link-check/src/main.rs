//! Links every controller of `mrdamp-embedded-control` into a `#![no_std]` bare-metal image:
//! the proof that the crate needs neither std nor an allocator. The weights are a `static`
//! (flash); the controllers' state lives on the stack (RAM). The image is not run.

#![no_std]
#![no_main]

use core::hint::black_box;
use core::panic::PanicInfo;

use mrdamp_embedded_control::{
    ContinuousState, ContinuousStateParams, Feedback, Heaviside, HeavisideParams, Hybrid, HybridParams,
    InverseNarx, InverseRnn, InverseRnnParams, NarxLayers, NarxWeights, Signum, SignumParams, Skyhook,
    SkyhookParams, SlidingMode, SlidingModeParams, ThesisNarxWeights,
};

/// The thesis-size inverse RNN's weights, checked at compile time. Zeros here (the size, not
/// the values, is what the image shows); firmware would generate this from a network file.
#[used]
static WEIGHTS: ThesisNarxWeights = match NarxWeights::new(
    NarxLayers::zeros(),
    [0.0, 0.0, 2.5],
    [850.0, 0.005, 1.3],
    3,
    Feedback::Parallel,
) {
    Ok(w) => w,
    Err(_) => panic!("invalid network"),
};

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    loop {}
}

/// The reset handler: build each controller once, then run the 1 kHz loop on opaque inputs.
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    let weights = black_box(&WEIGHTS);
    let (Ok(mut rnn), Ok(cs), Ok(mut hsf), Ok(mut sfm), Ok(sky), Ok(hybrid), Ok(smc)) = (
        InverseRnn::new(InverseNarx::new(weights), InverseRnnParams::vehicle()),
        ContinuousState::new(ContinuousStateParams::section_6_3_2()),
        Heaviside::new(HeavisideParams::vehicle()),
        Signum::new(SignumParams::section_5_7_2()),
        Skyhook::new(SkyhookParams::quarter_car()),
        Hybrid::new(HybridParams::quarter_car()),
        SlidingMode::new(SlidingModeParams::table_6_2()),
    ) else {
        loop {}
    };
    let mut reference = SlidingMode::initial_reference(0.0, 0.0);
    loop {
        let (x_b, v_b, x_w, v_w) = black_box((0.01, 0.1, 0.002, -0.05));
        let (x, f_a) = black_box((x_b - x_w, 150.0));
        let f_d = smc.force(&reference, x_b, v_b, x_w)
            + sky.force(v_b, v_b - v_w)
            + hybrid.force(v_b, v_w, v_b - v_w);
        let rate = smc.reference_derivative(&reference, x_w);
        reference = [reference[0] + 1e-3 * rate[0], reference[1] + 1e-3 * rate[1]];
        black_box(rnn.step(f_d, x));
        black_box(cs.step(f_d, f_a));
        black_box(hsf.step(f_d, f_a));
        black_box(sfm.step(f_d, f_a));
    }
}
