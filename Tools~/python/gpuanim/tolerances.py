"""Every tolerance the checker uses, each with the reason for its value."""

# Relative float-noise allowance added to the quantization bound, times the
# largest coordinate magnitude in the manifest's bounds. The spec sets it:
# float32 decoding (in a shader or in the baker) adds about 6e-8 of that
# magnitude, and the baker's own float32 arithmetic on offset and scale can move
# a value across a rounding boundary by a similar amount. 1e-6 leaves a margin
# of over 10x above that noise while staying far below any real quantization
# step (rgb24x2's step is 1.5e-5 of the scale).
NOISE_RELATIVE = 1e-6
