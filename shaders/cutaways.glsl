// The scene's cutaways (render/Scene.h), included by text in the fragment stage of every style:
// a fragment of a cuttable mesh inside one of them is not drawn. Where a cut meets a cuttable
// surface, a band cutLineWidthMm wide just outside the primitive is the cut line (0: none).
#include "cutaway_shapes.glsl"
uniform bool meshCuttable;
uniform float cutLineWidthMm;
in vec3 lpsPosition;
#include "cut_line.glsl"

bool cutAway() { return meshCuttable && insideAnyCutaway(lpsPosition); }

// Not cut away, but within the cut line's width of a cut (call after cutAway()).
bool onCutLine() {
  if (!meshCuttable || !(cutLineWidthMm > 0.0)) return false;
  for (int c = 0; c < cutawayCount; ++c)
    if (insideCutaway(c, lpsPosition, cutLineWidthMm)) return true;
  return false;
}
