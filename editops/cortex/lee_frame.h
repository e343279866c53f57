// Lee's (1996) Gabor-wavelet frame and its tight-frame reconstruction T ≈ 2/(A + B) Σ <T, ψ> ψ
// (thesis Eq. 5.12–5.13), the baseline the learned identity is compared with (Ch. 5.4.1): 16
// orientations, three frequencies per octave, translations at a stride of half a wavelength.
// Lee's wavelets are complex with the DC-compensated profile (κ = π, envelope 1:2); with
// translations every Δ texels the frame operator is the convolution Σ_j |ψ̂_j|² / Δ_j² (the
// continuous-translation limit, accurate while Δ is below the envelope's width). The wavelets
// carry no DC, so the image mean is added back separately.
#pragma once
#include <vector>

namespace bendrt {

struct LeeFrame {
    std::vector<double> transfer;  // 2/(A+B) · S(f) on the half spectrum (DC set to 1)
    double lower = 0, upper = 0;   // frame bounds A, B over the covered frequencies
    int wavelets = 0;              // orientations x frequencies
    double lowestFrequency = 0, highestFrequency = 0;  // cycles per texel
};

LeeFrame MakeLeeFrame(int rows, int cols, int orientations = 16, int stepsPerOctave = 3, double stride = 0.5);

}  // namespace bendrt
