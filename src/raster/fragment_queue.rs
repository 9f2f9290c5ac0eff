//! Fragments of an expensive shader, waiting to be shaded a full group of lanes at a time.
//!
//! The span loops shade a group of lanes for each pair of rows a primitive covers. With small
//! triangles most lanes of a group are outside the triangle or fail the depth test (the bench's
//! per-pixel lit spheres: 3.3 of 8 lanes shaded), which costs a shader that lights every pixel
//! as much as full groups would. For such a shader ([`FragmentShader::QUEUED`]) the span loops
//! only depth test a group and queue its passing fragments here, with their interpolated
//! varyings; the shader then runs on [`BLOCK`] queued fragments at once, from any primitives
//! of the run, and writes their colours.
//!
//! The pixels do not change: a fragment's colour depends on its varyings alone, the depth
//! test and depth write happen when the fragment is queued (in submission order, as before),
//! and the colours are written in the order the fragments were queued, so a pixel ends with
//! the colour of the last fragment that passed there. Nothing reads colours in between: a
//! queued shader runs only with fragment operations that write colours without reading them
//! (no blending or logic op: [`FragmentOps::needs_full_path`](super::FragmentOps)), and the
//! queue is emptied before a primitive's colours are written any other way and when the run
//! ends.
//!
//! [`FragmentShader::QUEUED`]: super::FragmentShader::QUEUED

use super::fragment_loop::read_range;
use super::simd::{lane_bits, permuted_lanes};
use super::{Lanes, MAX_VARYINGS};
use std::mem::MaybeUninit;

/// Fragments shaded at once: one group of AVX2's lanes.
pub(crate) const BLOCK: usize = 8;

/// Fragments queued at most. The queue is shaded when another group might not fit, all its
/// full blocks in one call: the call's set-up (the shader's constants, the target) is paid
/// once for them all; more blocks a call cost fewer instructions, less and less so past 8
/// (docs/performance.md).
const SLOTS: usize = 16 * BLOCK;

/// `PACK_ORDER[bits]`: the lanes whose bit is set in `bits`, in order, then zeros: the order
/// that moves a group's passing lanes to its front.
const PACK_ORDER: [[u8; BLOCK]; 1 << BLOCK] = {
    let mut table = [[0; BLOCK]; 1 << BLOCK];
    let mut bits = 0;
    while bits < 1 << BLOCK {
        let (mut lane, mut n) = (0, 0);
        while lane < BLOCK {
            if bits & (1 << lane) != 0 {
                table[bits][n] = lane as u8;
                n += 1;
            }
            lane += 1;
        }
        bits += 1;
    }
    table
};

/// `PASSING[bits]`: the lanes whose bit is set in `bits` (a table: without the CPU feature that
/// counts bits in one instruction, which Rust does not assume, counting takes five).
const PASSING: [u8; 1 << BLOCK] = {
    let mut table = [0; 1 << BLOCK];
    let mut bits = 0;
    while bits < 1 << BLOCK {
        table[bits] = (bits as u32).count_ones() as u8;
        bits += 1;
    }
    table
};

/// Queued fragments in slot order, the oldest in slot 0. A group is appended (whole, its
/// passing lanes moved to its front) only while it fits ([`FragmentQueue::is_nearly_full`]
/// says when not).
pub(crate) struct FragmentQueue {
    /// `values[i][slot]`: varying `i` of the fragment in `slot`, as the shader reads it
    /// (already divided by w); only the slots below `len` are set, for the varyings read.
    values: [[MaybeUninit<u32>; SLOTS]; MAX_VARYINGS],
    /// The fragments' indices in the target's pixels.
    pixels: [MaybeUninit<u32>; SLOTS],
    len: usize,
    /// The block handed to the shader; varyings the shader does not read stay zero (it is
    /// zeroed before its first use, so that a queue nobody uses costs nothing to make).
    block: MaybeUninit<[Lanes<BLOCK>; MAX_VARYINGS]>,
    block_zeroed: bool,
}

/// What [`FragmentQueue::shade`] hands each block to: a type rather than a closure, so that
/// its method is inlined into a caller compiled for AVX2 (a closure is compiled without).
pub(crate) trait BlockShader {
    /// Shades the fragments `0..count` of a block, whose varyings and pixels are given.
    fn shade(&mut self, varyings: &[Lanes<BLOCK>; MAX_VARYINGS], pixels: &[u32; BLOCK], count: usize);
}

/// The varyings `i < count` in the set `read` (a constant where inlined: the loop unrolls).
#[inline(always)]
fn each_read(count: usize, read: u64, mut f: impl FnMut(usize)) {
    for i in read_range(read, count) {
        if read & (1 << i) != 0 {
            f(i)
        }
    }
}

/// Writes `lanes` into `slots` from `at` (`at + L <= SLOTS`).
#[inline(always)]
fn store<const L: usize>(slots: &mut [MaybeUninit<u32>; SLOTS], at: usize, lanes: [u32; L]) {
    for (slot, value) in slots[at..at + L].iter_mut().zip(lanes) {
        slot.write(value);
    }
}

impl Default for FragmentQueue {
    fn default() -> Self {
        Self::new()
    }
}

impl FragmentQueue {
    pub fn new() -> Self {
        FragmentQueue {
            // SAFETY: arrays of `MaybeUninit` need no initialisation. (Written as repeated
            // `MaybeUninit::uninit()`, the compiler cleared all of them, for every queue made.)
            values: unsafe { MaybeUninit::uninit().assume_init() },
            pixels: unsafe { MaybeUninit::uninit().assume_init() },
            len: 0,
            block: MaybeUninit::uninit(),
            block_zeroed: false,
        }
    }

    /// Readies the queue for a run of primitives, whose shader may read other varyings than
    /// the last run's: the block is zeroed again before its next use.
    pub fn begin_run(&mut self) {
        debug_assert_eq!(self.len, 0, "a run ended with fragments queued");
        self.block_zeroed = false;
    }

    /// Whether a group of [`BLOCK`] lanes might not fit: the queue must be shaded first.
    #[inline(always)]
    pub fn is_nearly_full(&self) -> bool {
        self.len > SLOTS - BLOCK
    }

    /// Appends the lanes `k` whose `pass[k]` is all ones (the others are zero), in order: their
    /// varyings `values[i][k]` for the varyings `i < count` in the set `read` (a constant
    /// where this is inlined) and their pixel `pixel(k)`. The whole group is stored, passing
    /// lanes first, and the queue grows by the passing lanes: no branch per lane.
    #[inline(always)]
    pub fn push<const L: usize>(&mut self, values: &[Lanes<L>; MAX_VARYINGS], count: usize, read: u64, pass: &[u32; L], pixel: impl Fn(usize) -> u32) {
        debug_assert!(L <= BLOCK && !self.is_nearly_full());
        let bits = lane_bits(pass) as usize;
        let order: [u32; BLOCK] = PACK_ORDER[bits % (1 << BLOCK)].map(u32::from);
        let at = self.len;
        each_read(count, read, |i| store(&mut self.values[i], at, permuted_lanes(&values[i].map(f32::to_bits), &order)));
        let pixels: [u32; L] = std::array::from_fn(pixel);
        store(&mut self.pixels, at, permuted_lanes(&pixels, &order));
        self.len = at + PASSING[bits % (1 << BLOCK)] as usize;
    }

    /// Hands each full block to `shade` in turn, oldest first, with its pixels and the count of
    /// its fragments, and then, when `partial`, the fragments left; those not handed over move
    /// to the front. `count` and `read` are the varyings as [`FragmentQueue::push`] was given
    /// them. A block's lanes past its count hold what was there before: to be shaded and not
    /// written.
    #[inline(always)]
    pub fn shade(&mut self, partial: bool, count: usize, read: u64, shader: &mut impl BlockShader) {
        if !self.block_zeroed {
            self.block.write([[0.0; BLOCK]; MAX_VARYINGS]);
            self.block_zeroed = true;
        }
        // SAFETY: zeroed above, and only ever given numbers since.
        let block = unsafe { self.block.assume_init_mut() };
        let full = self.len / BLOCK;
        for b in 0..full {
            let slots = b * BLOCK..(b + 1) * BLOCK;
            // SAFETY (both): the slots below `len` are set, for the varyings read.
            each_read(count, read, |i| block[i] = unsafe { set_lanes(&self.values[i][slots.clone()]) });
            shader.shade(block, &unsafe { set_lanes(&self.pixels[slots]) }, BLOCK);
        }
        let (done, left) = (full * BLOCK, self.len % BLOCK);
        if partial && left > 0 {
            let mut pixels = [0; BLOCK];
            // SAFETY (both): as above.
            each_read(count, read, |i| unsafe { copy_set(&mut block[i], &self.values[i][done..self.len]) });
            unsafe { copy_set(&mut pixels, &self.pixels[done..self.len]) };
            shader.shade(block, &pixels, left);
            self.len = 0;
        } else {
            each_read(count, read, |i| self.values[i].copy_within(done..self.len, 0));
            self.pixels.copy_within(done..self.len, 0);
            self.len = left;
        }
    }
}

/// The [`BLOCK`] set slots `slots` as u32 or f32 (a copy of 32 bytes).
///
/// # Safety
/// `slots` must be [`BLOCK`] slots, every one set; `T` must be u32 or f32.
#[inline(always)]
unsafe fn set_lanes<T: Copy>(slots: &[MaybeUninit<u32>]) -> [T; BLOCK] {
    debug_assert_eq!(slots.len(), BLOCK);
    std::ptr::read_unaligned(slots.as_ptr().cast::<[T; BLOCK]>())
}

/// The set `slots` into the front of `into` (a run's last block, fewer than [`BLOCK`]).
///
/// # Safety
/// Every slot of `slots` must be set.
#[cold]
unsafe fn copy_set<T: Copy>(into: &mut [T; BLOCK], slots: &[MaybeUninit<u32>]) {
    for (value, slot) in into.iter_mut().zip(slots) {
        // SAFETY: `T` is u32 or f32 (see `shade`), and the slot is set.
        *value = std::mem::transmute_copy(&slot.assume_init());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lanes(values: &[f32]) -> [Lanes<4>; MAX_VARYINGS] {
        let mut v = [[0.0; 4]; MAX_VARYINGS];
        for (i, varying) in v.iter_mut().enumerate().take(3) {
            for k in 0..4 {
                varying[k] = values[k] + i as f32 * 100.0;
            }
        }
        v
    }

    /// Everything `shade` hands over: (pixel, varying 0, varying 2) per fragment.
    fn drain(q: &mut FragmentQueue, partial: bool, read: u64) -> Vec<(u32, f32, f32)> {
        let mut out = Collect { partial, out: vec![] };
        q.shade(partial, 3, read, &mut out);
        out.out
    }

    struct Collect {
        partial: bool,
        out: Vec<(u32, f32, f32)>,
    }

    impl BlockShader for Collect {
        fn shade(&mut self, varyings: &[Lanes<BLOCK>; MAX_VARYINGS], pixels: &[u32; BLOCK], count: usize) {
            assert!(self.partial || count == BLOCK);
            self.out.extend((0..count).map(|k| (pixels[k], varyings[0][k], varyings[2][k])));
        }
    }

    #[test]
    fn passing_lanes_come_out_in_order_a_block_at_a_time() {
        let mut q = FragmentQueue::new();
        let all = 0b111;
        let mut taken = vec![];
        // Enough for the queue to fill several times.
        let groups = SLOTS as u32;
        for group in 0..groups {
            let base = group as f32 * 10.0;
            // Lanes 1 and 3 pass in even groups, all four in odd ones.
            let pass = if group % 2 == 0 { [0, !0, 0, !0] } else { [!0; 4] };
            q.push(&lanes(&[base, base + 1.0, base + 2.0, base + 3.0]), 3, all, &pass, |k| group * 4 + k as u32);
            if q.is_nearly_full() {
                taken.extend(drain(&mut q, false, all));
                assert!(q.len < BLOCK);
            }
        }
        assert!(!taken.is_empty());
        taken.extend(drain(&mut q, true, all));
        assert_eq!(q.len, 0);
        assert!(taken.len() > 2 * SLOTS, "the queue filled more than twice");
        let expected: Vec<(u32, f32, f32)> = (0..groups)
            .flat_map(|g: u32| if g % 2 == 0 { vec![1, 3] } else { vec![0, 1, 2, 3] }.into_iter().map(move |k| (g, k)))
            .map(|(g, k)| (g * 4 + k, (g * 10 + k) as f32, (g * 10 + k) as f32 + 200.0))
            .collect();
        assert_eq!(taken, expected);
    }

    #[test]
    fn unread_varyings_stay_zero() {
        let mut q = FragmentQueue::new();
        q.push(&lanes(&[1.0, 2.0, 3.0, 4.0]), 3, 0b010, &[!0; 4], |k| k as u32);
        struct Check(usize);
        impl BlockShader for Check {
            fn shade(&mut self, v: &[Lanes<BLOCK>; MAX_VARYINGS], _: &[u32; BLOCK], count: usize) {
                assert_eq!((count, v[1][..4].to_vec()), (4, vec![101.0, 102.0, 103.0, 104.0]));
                assert!(v[0].iter().chain(&v[2]).all(|&x| x == 0.0));
                self.0 += 1;
            }
        }
        let mut check = Check(0);
        q.shade(true, 3, 0b010, &mut check);
        assert_eq!(check.0, 1);
    }
}
