"""Every tolerance the checker uses, each with the reason for its value."""

# Relative float-noise allowance added to the quantization bound, times the
# largest coordinate magnitude in the manifest's bounds. The spec sets it:
# float32 decoding (in a shader or in the baker) adds about 6e-8 of that
# magnitude, and the baker's own float32 arithmetic on offset and scale can move
# a value across a rounding boundary by a similar amount. 1e-6 leaves a margin
# of over 10x above that noise while staying far below any real quantization
# step (rgb24x2's step is 1.5e-5 of the scale).
NOISE_RELATIVE = 1e-6

# --- Spec rules (gpuanim.rules) ---------------------------------------------

# Manifest bounds and sampler params are float32 values computed from the same
# float32 positions as the reference frames; they match the reference (and the
# spec's formulas) within the same float-noise allowance as the decode, i.e.
# NOISE_RELATIVE times the largest bound magnitude. A reference written with 7
# significant digits (5e-8 relative) still passes.
BOUNDS_RELATIVE = NOISE_RELATIVE

# --- Diagnoses (gpuanim.diagnose) -------------------------------------------

# A candidate fix *explains* a failing clip when, after it, at least this
# fraction of the clip's components are within the bound the fix leaves. Not
# 1.0: a fix modelled with clamped addressing leaves the wrapped edge texels of
# a map, or the end frames of a clip, slightly off; one in a thousand still
# rules out every wrong candidate on the test bundles (37 vertices, 5 frames:
# 555 components, so there one miss is already too many).
EXPLAINED_FRACTION = 0.999

# ... and its RMS error (in quantization steps) must fall by at least this
# factor: a fix that leaves the error as it was explains nothing, even where its
# own bound is loose (the sRGB fix's bound is ~6 steps on dark values). Only
# just above 1: a fault smaller than a step (a half-frame shift of slow motion
# at 60 fps) fails few components and moves the RMS error, which quantization
# noise rules (0.29 steps), by only ~10%.
EXPLAINED_GAIN = 1.02

# A candidate that explains nothing but cuts the RMS error by at least this
# factor is still shown, as a *possible* cause (e.g. a half-frame shift on real
# motion, which is not exactly the average of adjacent frames).
POSSIBLE_GAIN = 4.0

# ... and brings at least this share of the failing components within the
# bound: the RMS error is easily ruled by a few outliers (one wild reference
# vertex), which a wrong fix can move without explaining anything.
POSSIBLE_SHARE = 0.5

# The sampler-param refit is a least-squares fit; its residual bound grows by
# this many standard errors of the fitted line (negligible for real clips,
# about a tenth of a step for the 555 components of a test clip).
FIT_STANDARD_ERRORS = 4.0

# Vertex-order matching compares each vertex's path over at most this many
# frames of the clip (spread evenly): one frame cannot tell apart vertices that
# meet in the rest pose, eight make coincidences as good as impossible.
MATCH_FRAMES = 8

# ... for at most this many vertices (evenly spaced), against every reference
# vertex: a sample of 2048 measures a mismatched fraction to about 1% and keeps
# the brute-force search to 2048 x vertexCount distances.
MATCH_VERTICES = 2048

# --- Normals (gpuanim.normalcheck) ------------------------------------------

# Float slack, in degrees, added to a normal encoding's bound (0.0586 degrees for
# oct24, normals.BOUND_DEGREES). The spec sets it ("What gpuanim-check verifies"):
# float32 normals (the reference frames' and a baker's float32 arithmetic before
# it encodes) are off their exact direction by a few float32 steps, each 6e-8
# radians or 3.4e-6 degrees; 1e-4 leaves a margin of some ten times and is still
# 586 times below the bound itself.
NORMAL_SLACK_DEGREES = 1e-4
