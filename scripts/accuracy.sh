#!/usr/bin/env bash
# Writes docs/accuracy.md: the worst error, in ulp of the largest magnitude of
# each output, of every conversion and pose operation against the committed
# 80-digit references (tests/data/conversion_reference.txt, written by
# scripts/conversion_reference.py), as tests/conversion_accuracy.rs measures
# it (the test also enforces the contract on every run of the test command).
set -euo pipefail
cd "$(dirname "$0")/.."
rows="$(mktemp)"
lie="$(mktemp)"
trig="$(mktemp)"
atan="$(mktemp)"
RIGID_ACCURACY_TABLE="$rows" cargo test --locked --release --test conversion_accuracy -q >/dev/null
RIGID_LIE_TABLE="$lie" cargo test --locked --release --test lie_accuracy -q >/dev/null
RIGID_TRIG_TABLE="$trig" RIGID_ATAN2_TABLE="$atan" cargo test --locked --release --test trig_accuracy -q >/dev/null
cpu="$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1)"
{
  echo "# Accuracy of the conversions and pose operations"
  echo
  echo "Written by \`bash scripts/accuracy.sh\` on $(date -u +%Y-%m-%d), commit"
  echo "\`$(git rev-parse --short HEAD)\`, $(uname -m) ($cpu)."
  echo
  echo "Each row is the worst error over the committed cases, in ulp of the"
  echo "largest magnitude of the output (rotation and translation of a pose each"
  echo "measured against its own), against references computed at 80 digits with"
  echo "mpmath from the exact double inputs by the textbook formula, not rigid's"
  echo "algorithm (\`scripts/conversion_reference.py\`). Angles are compared modulo"
  echo "2π; where they are ill-conditioned (|cos pitch| < 1e-3) they are judged as"
  echo "the rotation they make (the largest entry of R(angles) − R, in ulp of the"
  echo "largest angle). The inputs: tiny rotations (10⁻ᵏ rad, k = 1..15, either"
  echo "quaternion sign), pitch at ±(π/2 − 10⁻ᵏ), yaw and roll at ±(π − 10⁻ᵏ),"
  echo "unnormalized quaternions (1e-100 … 1e100), a fixed-seed bulk, translations"
  echo "from 1e-300 to 1e300; for SLERP, quaternion pairs 10⁻ᵏ and π − 10⁻ᵏ rad"
  echo "apart, either sign, some unnormalized (in the unit band and beyond), at"
  echo "t from 0 to 1. The contract, enforced by"
  echo "\`tests/conversion_accuracy.rs\`: 4 ulp for a conversion, 8 for a"
  echo "composite pose operation or an interpolation."
  echo
  echo "Near each singularity, beside MRPT and Eigen: docs/deviations.md."
  echo
  echo "| function | cases | worst (ulp) | bound (ulp) |"
  echo "|---|---:|---:|---:|"
  cat "$rows"
  echo
  echo "## SO(3) and SE(3)"
  echo
  echo "The exponentials, logarithms and Jacobians against references computed at"
  echo "80 digits by \`scripts/lie_reference.py\` (mpmath power series, independent"
  echo "of the closed forms; \`tests/data/lie_reference.rs\`), as"
  echo "\`tests/lie_accuracy.rs\` measures them: the worst max |rigid − ref| / max"
  echo "|ref| over the entries (log: ‖Δω‖/‖ω‖) in each regime of θ = ‖ω‖. The"
  echo "contract: 1e-15, and 2e-15 absolute near π. \`SO3 ∂log/∂vec(R)\` (MRPT"
  echo "\`SO<3>::jacob_dlogv_dv\`, eq. 10.11) is the derivative in R's nine entries"
  echo "taken as independent, against mpmath's numerical derivative of"
  echo "θ/(2 sin θ)·vee(R − Rᵀ), θ = acos((tr R − 1)/2), at the rounded exp: off"
  echo "SO(3) by that rounding it is conditioned as (π − θ)⁻², its bound"
  echo "1e-15/(π − θ)²; the C ABI refuses the band of 1e-8·π below π."
  echo
  cat "$lie"
  echo
  echo "## sin and cos"
  echo
  echo "\`trig::sin_cos\`, which every rotation the core builds from angles uses"
  echo "(yaw-pitch-roll, exp, SLERP), against sin and cos at 60 digits"
  echo "(\`scripts/trig_reference.py\`, mpmath; \`tests/data/trig_reference.txt\`)"
  echo "as \`tests/trig_accuracy.rs\` measures it, in ulp of the exact value:"
  echo "pose angles and half angles, tiny and huge inputs, the doubles nearest"
  echo "k·π/2 for k < 2²⁰ and both sides of the quadrant boundaries. The"
  echo "contract: below 1 ulp. Beside it, glibc's \`sincos\` on the same inputs."
  echo
  echo "| function | cases | rigid worst (ulp) | libm worst (ulp) |"
  echo "|---|---:|---:|---:|"
  cat "$trig"
  echo
  echo "## atan2"
  echo
  echo "\`trig::atan2\`, which every angle the core extracts uses (log, yaw-pitch-roll,"
  echo "spherical coordinates): the arctangent of the smaller magnitude over the"
  echo "larger, the ratio folded into its reduction within 7/16 of 0 by atan(1/2)"
  echo "or π/4 (one division), then a polynomial of degree 23"
  echo "(\`trig::atan_ratio\`; no libm call), then ±π or π/2 − it, against"
  echo "atan2 at 60 digits"
  echo "(\`scripts/trig_reference.py --atan2\`; \`tests/data/atan2_reference.txt\`)"
  echo "over the circle at scales 1e-300 to 1e300, both sides of |y| = |x| and of"
  echo "the reduction's switches (|y/x| = 7/16, 11/16), near"
  echo "the axes and ±π and at subnormal ratios. The contract: at most 2 ulp."
  echo "Beside it, glibc's \`atan2\` on the same inputs."
  echo
  echo "| function | cases | rigid worst (ulp) | libm worst (ulp) |"
  echo "|---|---:|---:|---:|"
  cat "$atan"
} > docs/accuracy.md
rm -f "$rows" "$lie" "$trig" "$atan"
echo "wrote docs/accuracy.md"
