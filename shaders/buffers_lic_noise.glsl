// Storage buffers (included by text): where the flow texture's noise is sampled, per sorted
// fragment (lic_noise_points.comp.glsl). Apart from buffers_lic.glsl so that the passes that do
// not sample noise stay within the 16 blocks Mesa allows a stage.
// BINDING_* come from the one table in modules/render/src/BufferBindings.h.
// The LPS point times the lower octave's scale (xyz) and the upper octave's weight (w).
layout(std430, binding = BINDING_LIC_NOISE_POINT) buffer LicNoisePoint { vec4 licNoisePoint[]; };
// How far the noise is lowered at the fragment's pixel (Eq. 38).
layout(std430, binding = BINDING_LIC_NOISE_LOWERING) buffer LicNoiseLowering { float licNoiseLowering[]; };
