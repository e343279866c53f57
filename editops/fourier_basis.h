// The Fourier basis of appearance bending: 2D real-to-complex FFTs of texture planes through
// FFTW (single precision), plans cached per size and shared by all threads. FFTW is
// unnormalised; these functions scale the inverse by 1/(rows*cols) so that a round trip is the
// identity.
#pragma once
#include <complex>
#include <functional>
#include <span>
#include <vector>

namespace bendrt {

// The frequency of DFT bin (ky, kx) of a rows x cols plane in cycles per texel, by the exact
// convention of the bend operator: nu = (kx'/cols, ky'/rows) with kx' = kx for kx <= cols/2
// else kx - cols (the same for ky); returns |nu|.
double BinFrequency(int ky, int kx, int rows, int cols);

// Multiplies the spectrum of a real rows x cols plane (row-major, in place) by gain(|nu|),
// |nu| in cycles per texel as BinFrequency. A gain that depends on |nu| only is symmetric
// (G(-nu) = G(nu)), so the result is real; it is computed through FFTW's r2c/c2r pair as
// x + IFFT((G - 1) F), so that gain 1 leaves the plane bit-identical.
void ApplyRadialGain(std::span<float> plane, int rows, int cols, const std::function<double(double)> &gain);

// The same in two steps, for many planes with one gain: the table holds (G - 1) / (rows*cols)
// per bin of FFTW's half spectrum (rows x (cols/2 + 1)), empty when G is 1 everywhere.
std::vector<float> RadialGainTable(int rows, int cols, const std::function<double(double)> &gain);
void ApplyGainTable(std::span<float> plane, int rows, int cols, const std::vector<float> &table);

// The half spectrum (FFTW's r2c layout, rows x (cols/2 + 1), unnormalised) of a real plane.
std::vector<std::complex<float>> HalfSpectrum(std::span<const float> plane, int rows, int cols);

// The real plane of a half spectrum (FFTW's c2r), scaled by 1/(rows*cols): the inverse of
// HalfSpectrum. With it a circular convolution is RealFromHalfSpectrum(HalfSpectrum(a) * HalfSpectrum(b)).
std::vector<float> RealFromHalfSpectrum(const std::vector<std::complex<float>> &spectrum, int rows, int cols);

// x + IFFT(delta * F) for a complex transfer change `delta` over the half spectrum, already
// scaled by 1/(rows*cols). A Hermitian-symmetric transfer (the spectrum of a real kernel) keeps
// the plane real; delta = 0 leaves it bit-identical.
void ApplyTransferDelta(std::span<float> plane, int rows, int cols, const std::vector<std::complex<float>> &delta);

// The power spectrum sum |F|^2 / (rows*cols) of the bins with lo < |nu| < hi (Parseval: over all
// bins it equals the plane's energy sum x^2).
double BandEnergy(std::span<const float> plane, int rows, int cols, double lo, double hi);

}  // namespace bendrt
