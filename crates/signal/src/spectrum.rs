//! Amplitude spectrum and Welch power spectral density, on realfft.

use mrdamp_core::{Error, Result, ensure_positive};
use realfft::RealFftPlanner;
use realfft::num_complex::Complex;

/// Forward real FFT of `input` (length N), returning the N/2 + 1 complex bins.
pub(crate) fn forward(input: &[f64]) -> Result<Vec<Complex<f64>>> {
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(input.len());
    let mut buf = input.to_vec();
    let mut out = fft.make_output_vec();
    fft.process(&mut buf, &mut out).map_err(|e| Error::data("realfft forward", e.to_string()))?;
    Ok(out)
}

/// Inverse real FFT of the N/2 + 1 bins `spectrum` to a length-`n` signal, *unnormalised*
/// (divide by `n` to invert [`forward`]). The imaginary parts of the DC bin, and of the
/// Nyquist bin when `n` is even, are set to zero first, as a real signal requires.
pub(crate) fn inverse(mut spectrum: Vec<Complex<f64>>, n: usize) -> Result<Vec<f64>> {
    let mut planner = RealFftPlanner::<f64>::new();
    let ifft = planner.plan_fft_inverse(n);
    if let Some(c) = spectrum.first_mut() {
        c.im = 0.0;
    }
    if n.is_multiple_of(2)
        && let Some(c) = spectrum.last_mut()
    {
        c.im = 0.0;
    }
    let mut out = ifft.make_output_vec();
    ifft.process(&mut spectrum, &mut out).map_err(|e| Error::data("realfft inverse", e.to_string()))?;
    Ok(out)
}

/// One period of a cosine series on `n` samples: `x_j = Σ_k A_k cos(2π k j / n + φ_k)` for
/// `j = 0..n`, with `A_k = amplitudes[k]` and `φ_k = phases[k]` (rad) for the harmonics
/// `k = 0..amplitudes.len()`, by one inverse real FFT (exact up to round-off). Sampled at an
/// interval `h` (s or m), harmonic `k` has the frequency `k/(n·h)` (Hz or cycles/m); its
/// derivative with respect to time or distance is the series with amplitudes
/// `A_k·2πk/(n·h)` and phases `φ_k + π/2`. Output unit = the amplitudes' unit.
///
/// # Errors
/// [`Error::InvalidParameter`] when `n < 2`, the slices differ in length, there are more
/// than `n/2` harmonics (the Nyquist bin and above are not allowed), or a value is not finite.
pub fn cosine_series(amplitudes: &[f64], phases: &[f64], n: usize) -> Result<Vec<f64>> {
    if n < 2 {
        return Err(Error::invalid("n", n, "must be >= 2 (samples)"));
    }
    if phases.len() != amplitudes.len() {
        return Err(Error::invalid(
            "phases.len",
            phases.len(),
            format!("must equal amplitudes.len = {}", amplitudes.len()),
        ));
    }
    let max_harmonics = n.div_ceil(2);
    if amplitudes.len() > max_harmonics {
        return Err(Error::invalid(
            "amplitudes.len",
            amplitudes.len(),
            format!("must be <= {max_harmonics} for n = {n} samples (below the Nyquist bin)"),
        ));
    }
    if let Some(i) = amplitudes.iter().chain(phases).position(|v| !v.is_finite()) {
        return Err(Error::invalid("cosine_series input", i, "every amplitude and phase must be finite"));
    }
    // realfft's inverse gives x_j = X_0 + 2 Re Σ_{k≥1} X_k e^{2πi kj/n} (+ Nyquist term):
    // X_0 = A_0 cos φ_0 and X_k = A_k e^{iφ_k} / 2.
    let mut spectrum = vec![Complex::new(0.0, 0.0); n / 2 + 1];
    for (k, (a, p)) in amplitudes.iter().zip(phases).enumerate() {
        spectrum[k] = if k == 0 { Complex::new(a * p.cos(), 0.0) } else { Complex::from_polar(0.5 * a, *p) };
    }
    inverse(spectrum, n)
}

/// Frequencies (Hz) of the N/2 + 1 one-sided bins of a length-`n` record sampled at `dt` (s).
fn bin_freqs(n: usize, dt: f64) -> Vec<f64> {
    let df = 1.0 / (n as f64 * dt);
    (0..=n / 2).map(|k| k as f64 * df).collect()
}

/// True for the bins that appear once in a one-sided spectrum (DC, and Nyquist when `n` is
/// even); the others stand for a pair of ± frequencies.
fn unpaired(k: usize, n: usize) -> bool {
    k == 0 || (n.is_multiple_of(2) && k == n / 2)
}

/// Single-sided amplitude spectrum of `signal` sampled at `dt` (s): returns the frequencies
/// (Hz, `k / (N·dt)`, k = 0..=N/2) and the magnitudes (signal unit).
///
/// Scaled so that a sine `A·sin(2π f t)` whose frequency falls on a bin gives `A` at that
/// bin: `|X_k|·2/N`, except `|X_k|/N` at DC and at Nyquist (N even), where a real signal has
/// one bin, not a pair. No window is applied.
///
/// # Errors
/// [`Error::InvalidParameter`] when `dt` is not finite and > 0 or `signal` is empty.
pub fn fft_magnitude(signal: &[f64], dt: f64) -> Result<(Vec<f64>, Vec<f64>)> {
    ensure_positive("dt", dt, "s")?;
    let n = signal.len();
    if n == 0 {
        return Err(Error::invalid("signal.len", 0, "must be >= 1 (samples)"));
    }
    let spec = forward(signal)?;
    let mags = spec
        .iter()
        .enumerate()
        .map(|(k, c)| c.norm() * if unpaired(k, n) { 1.0 } else { 2.0 } / n as f64)
        .collect();
    Ok((bin_freqs(n, dt), mags))
}

/// The periodic Hann window of length `n`: `w_j = 0.5 (1 − cos(2π j / n))` (dimensionless).
pub fn hann(n: usize) -> Vec<f64> {
    (0..n).map(|j| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * j as f64 / n as f64).cos())).collect()
}

/// Welch estimate of the one-sided power spectral density of `signal` sampled at `dt` (s):
/// returns the frequencies (Hz) and the PSD (signal unit²/Hz).
///
/// The record is cut into segments of `segment_len` samples that overlap by `overlap`
/// samples (step `segment_len − overlap`; a tail shorter than a segment is dropped). Each
/// segment has its mean removed, is multiplied by a periodic [`hann`] window `w` and
/// transformed; `P_k = c_k |X_k|² · dt / Σ w²`, with `c_k = 2` for the paired bins and 1 at
/// DC and Nyquist, averaged over the segments ("density" scaling, as scipy's `welch`). Hence
/// `Σ_k P_k · Δf`, with `Δf = 1/(segment_len·dt)`, equals the mean over the segments of
/// `Σ w²x² / Σ w²`, which estimates the variance of a stationary signal.
///
/// # Errors
/// [`Error::InvalidParameter`] when `dt` is not finite and > 0, `segment_len < 2`,
/// `segment_len > signal.len()`, or `overlap >= segment_len`.
pub fn welch_psd(
    signal: &[f64],
    dt: f64,
    segment_len: usize,
    overlap: usize,
) -> Result<(Vec<f64>, Vec<f64>)> {
    ensure_positive("dt", dt, "s")?;
    if segment_len < 2 || segment_len > signal.len() {
        return Err(Error::invalid(
            "segment_len",
            segment_len,
            format!("must be within [2, signal.len = {}] (samples)", signal.len()),
        ));
    }
    if overlap >= segment_len {
        return Err(Error::invalid(
            "overlap",
            overlap,
            format!("must be < segment_len = {segment_len} (samples)"),
        ));
    }
    let step = segment_len - overlap;
    let window = hann(segment_len);
    let w2: f64 = window.iter().map(|w| w * w).sum();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(segment_len);
    let mut buf = fft.make_input_vec();
    let mut out = fft.make_output_vec();
    let mut psd = vec![0.0; segment_len / 2 + 1];
    let mut count = 0usize;
    let mut start = 0usize;
    while start + segment_len <= signal.len() {
        let seg = &signal[start..start + segment_len];
        let m = seg.iter().sum::<f64>() / segment_len as f64;
        for ((b, x), w) in buf.iter_mut().zip(seg).zip(&window) {
            *b = (x - m) * w;
        }
        fft.process(&mut buf, &mut out).map_err(|e| Error::data("realfft forward", e.to_string()))?;
        for (k, (p, c)) in psd.iter_mut().zip(&out).enumerate() {
            *p += c.norm_sqr() * if unpaired(k, segment_len) { 1.0 } else { 2.0 };
        }
        count += 1;
        start += step;
    }
    let scale = dt / (w2 * count as f64);
    psd.iter_mut().for_each(|p| *p *= scale);
    Ok((bin_freqs(segment_len, dt), psd))
}

#[cfg(test)]
#[path = "spectrum_tests.rs"]
mod tests;
