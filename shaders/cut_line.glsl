// The colour cut lines are drawn in (shaders/cutaways.glsl), in every style: a saturated amber
// that none of the palette's surface colours comes near.
const vec3 CUT_LINE_COLOUR = vec3(1.0, 0.72, 0.0);
