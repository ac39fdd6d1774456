//! Animations from rendered frames: the frame files' names and an animated
//! GIF (each frame quantised to its own 256-colour palette).

use std::io::Write;

use thiserror::Error;

use super::headless::Image;

/// Why a GIF could not be written.
#[derive(Debug, Error)]
pub enum GifError {
    #[error("GIF encoding failed: {0}")]
    Encode(#[from] gif::EncodingError),
    #[error("GIF output failed: {0}")]
    Io(#[from] std::io::Error),
    #[error("frame is {0}x{1}, the GIF is {2}x{3}")]
    Size(u32, u32, u32, u32),
}

/// The name of frame `k` of a PNG sequence (sorted by name = in time).
pub fn frame_name(k: usize) -> String {
    format!("frame_{k:05}.png")
}

/// The delay of one frame at `fps`, in the GIF's hundredths of a second
/// (at least 1).
pub fn gif_delay(fps: f64) -> u16 {
    (100.0 / fps).round().clamp(1.0, f64::from(u16::MAX)) as u16
}

/// Writes frames one at a time into an endlessly looping GIF (nothing is
/// kept in memory but the frame at hand).
pub struct GifWriter<W: Write> {
    encoder: gif::Encoder<W>,
    size: [u32; 2],
    delay: u16,
}

impl<W: Write> GifWriter<W> {
    /// A GIF of `size` pixels (each side at most 65535) playing at `fps`.
    pub fn new(out: W, size: [u32; 2], fps: f64) -> Result<Self, GifError> {
        let side = |n: u32| u16::try_from(n).map_err(|_| GifError::Size(n, n, 65535, 65535));
        let mut encoder = gif::Encoder::new(out, side(size[0])?, side(size[1])?, &[])?;
        encoder.set_repeat(gif::Repeat::Infinite)?;
        Ok(Self {
            encoder,
            size,
            delay: gif_delay(fps),
        })
    }

    /// Appends one frame (of the GIF's size).
    pub fn add(&mut self, image: &Image) -> Result<(), GifError> {
        let [w, h] = self.size;
        if [image.width, image.height] != self.size {
            return Err(GifError::Size(image.width, image.height, w, h));
        }
        let mut rgba = image.rgba.clone();
        // Speed 10 of 1..=30: NeuQuant's usual balance of time and colour.
        let mut frame = gif::Frame::from_rgba_speed(w as u16, h as u16, &mut rgba, 10);
        frame.delay = self.delay;
        self.encoder.write_frame(&frame)?;
        Ok(())
    }

    /// Writes the trailer and flushes.
    pub fn finish(self) -> Result<(), GifError> {
        let mut out = self.encoder.into_inner()?;
        out.flush()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_round_to_hundredths() {
        assert_eq!(gif_delay(25.0), 4);
        assert_eq!(gif_delay(30.0), 3);
        assert_eq!(gif_delay(100.0), 1);
        assert_eq!(gif_delay(0.5), 200);
    }

    /// Two frames of different colours come back as two frames with the
    /// delay asked for and the colours kept.
    #[test]
    fn gif_round_trip() {
        let frame = |c: [u8; 4]| Image {
            width: 8,
            height: 4,
            rgba: c.repeat(32),
        };
        let mut bytes = Vec::new();
        let mut g = GifWriter::new(&mut bytes, [8, 4], 20.0).unwrap();
        g.add(&frame([200, 10, 10, 255])).unwrap();
        g.add(&frame([10, 10, 200, 255])).unwrap();
        assert!(g
            .add(&Image {
                width: 4,
                ..frame([0; 4])
            })
            .is_err());
        g.finish().unwrap();
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let mut d = opts.read_info(bytes.as_slice()).unwrap();
        let mut got = Vec::new();
        while let Some(f) = d.read_next_frame().unwrap() {
            got.push((f.delay, f.buffer[..4].to_vec()));
        }
        assert_eq!(got.len(), 2);
        assert!(got.iter().all(|(d, _)| *d == 5));
        let red = &got[0].1;
        let blue = &got[1].1;
        assert!(red[0] > 150 && red[2] < 60, "{red:?}");
        assert!(blue[2] > 150 && blue[0] < 60, "{blue:?}");
    }
}
