//! Images the band jobs read while the context goes on: texture images first.
//!
//! A queued primitive is drawn later, on another thread, with the state it was queued with
//! (`deferred.rs`). What its shader reads must stay as it was until then, however the program
//! changes it meanwhile (glTexSubImage on a texture that queued primitives still sample). So a
//! [`SharedImage`] is an `Arc` of its texels that a shader holds a clone of: the image is never
//! changed while shared. The context changes its own copy through [`SharedImage::edit`], which
//! copies the texels first when a queued state still holds them (copy on write), and counts a
//! new version, so that whatever was made from the old one (a shader, a state snapshot) knows
//! to be made again.

use std::sync::Arc;

/// An image of RGBA texels, row by row from the bottom (as GL gives texture images).
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    width: usize,
    height: usize,
    texels: Vec<[u8; 4]>,
}

impl Image {
    /// A `width` x `height` image of `texels` (missing ones transparent black, extra ones dropped).
    pub fn new(width: usize, height: usize, mut texels: Vec<[u8; 4]>) -> Image {
        texels.resize(width.saturating_mul(height), [0; 4]);
        Image { width, height, texels }
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// The texel at column `x` and row `y`, `None` outside the image.
    #[inline]
    pub fn texel(&self, x: usize, y: usize) -> Option<[u8; 4]> {
        if x < self.width && y < self.height { self.texels.get(y * self.width + x).copied() } else { None }
    }

    /// The texels, row by row.
    pub fn texels_mut(&mut self) -> &mut [[u8; 4]] {
        &mut self.texels
    }
}

/// An image shared with the band jobs (see the module's comment), and its version.
#[derive(Clone, Debug)]
pub struct SharedImage {
    image: Arc<Image>,
    version: u64,
}

impl SharedImage {
    pub fn new(image: Image) -> SharedImage {
        SharedImage { image: Arc::new(image), version: 0 }
    }

    /// The image as it is now, for a shader or a snapshot to hold: it stays as it is, whatever
    /// [`SharedImage::edit`] does afterwards.
    pub fn share(&self) -> Arc<Image> {
        self.image.clone()
    }

    /// The image to change, copied first if a shader or a queued state still holds it (they
    /// keep the image they were given). Counts a new version.
    pub fn edit(&mut self) -> &mut Image {
        self.version += 1;
        Arc::make_mut(&mut self.image)
    }

    /// How many times the image was edited: what was made from version `n` is stale once the
    /// version is past `n`.
    pub fn version(&self) -> u64 {
        self.version
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::{FragmentOps, FragmentShader, Fragments, Framebuffer, Lanes, RasterState, RasterVertex, Shading};

    /// Colours each fragment with the texel under its window position.
    struct Sampler {
        image: Arc<Image>,
    }

    impl FragmentShader for Sampler {
        const READS_POSITION: bool = true;

        fn shade<const L: usize>(&self, _: &[Lanes<L>; crate::raster::MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
            let [x, y] = fragments.window_position();
            for k in 0..L {
                let texel = self.image.texel(x[k] as usize, y[k] as usize).unwrap_or([0; 4]);
                (0..4).for_each(|c| rgba[c][k] = texel[c] as f32 / 255.0);
            }
        }
    }

    /// A triangle over the whole `size` x `size` frame.
    fn covering(size: f32) -> [RasterVertex; 3] {
        let corner = |x: f32, y: f32| RasterVertex { x, y, z: 0.5, inv_w: 1.0, ..RasterVertex::default() };
        [corner(-1.0, -1.0), corner(3.0 * size, -1.0), corner(-1.0, 3.0 * size)]
    }

    /// Primitives queued before an edit are drawn with the image they were queued with, on any
    /// number of threads, while those queued after see the edit; the queued ones kept the old
    /// texels alive by themselves (the edit copied them).
    #[test]
    fn queued_primitives_keep_the_image_they_were_queued_with() {
        const SIZE: usize = 64;
        let gradient = Image::new(SIZE, SIZE, (0..SIZE * SIZE).map(|i| [(i % SIZE) as u8 * 4, (i / SIZE) as u8 * 4, 0, 255]).collect());
        for threads in [1, 2, 4] {
            let mut image = SharedImage::new(gradient.clone());
            let mut fb = Framebuffer::new(SIZE, SIZE);
            fb.set_threads(threads);
            // The left half queued with the gradient, handed to the drawer while it fills.
            let left = FragmentOps { scissor: Some(crate::raster::PixelRect { x0: 0, y0: 0, x1: SIZE as i32 / 2, y1: SIZE as i32 }), ..FragmentOps::default() };
            let id = fb.register_state(RasterState { ops: left, varying_count: 0, program: Arc::new(Sampler { image: image.share() }), samples: None });
            for _ in 0..3000 {
                fb.queue_triangle(covering(SIZE as f32).each_ref(), Shading::Smooth, id);
            }
            let (before, queued_with) = (image.version(), image.share());
            // The program paints the image white while those are queued or drawing.
            image.edit().texels_mut().fill([255; 4]);
            assert_eq!(image.version(), before + 1);
            assert!(!Arc::ptr_eq(&queued_with, &image.share()) && *queued_with == gradient, "the edit copied the shared texels");
            let right = FragmentOps { scissor: Some(crate::raster::PixelRect { x0: SIZE as i32 / 2, y0: 0, x1: SIZE as i32, y1: SIZE as i32 }), ..FragmentOps::default() };
            let id = fb.register_state(RasterState { ops: right, varying_count: 0, program: Arc::new(Sampler { image: image.share() }), samples: None });
            fb.queue_triangle(covering(SIZE as f32).each_ref(), Shading::Smooth, id);
            fb.finish();
            for y in 0..SIZE {
                for x in 0..SIZE {
                    let expected = if x < SIZE / 2 { gradient.texel(x, y).unwrap() } else { [255; 4] };
                    assert_eq!(fb.pixel(x, y), Some(expected), "{threads} threads, pixel ({x}, {y})");
                }
            }
        }
    }
}
