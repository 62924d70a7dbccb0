// The frame rates the project can have (the core's playhead plays at them, core/studio/playhead).
export const FRAME_RATES = Object.freeze([12, 24, 25, 30]);
