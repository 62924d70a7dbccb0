// The timeline's drawn arcs of motion (core/anim/motion_path.hpp): ✎ Path is the Path tool
// (data-tool="path": the panels choose it), which draws on the camera's picture, so choosing it
// goes there; Remove path takes the shown instance's path away (one undo step).
import { $ } from './dom.js';

export class MotionPathButtons {
  constructor(studio, animator) {
    this.studio = studio;
    this.core = studio.core;
    this.animator = animator;
  }

  bind() {
    $('tl-remove-path').addEventListener('click', () => this.remove());
    this.studio.onFrame((state) => {
      const inst = state.timelineInstance();
      const paths = state.document.timeline?.motionPaths ?? [];
      $('tl-remove-path').disabled = !(inst && paths.includes(inst.id));
    });
  }

  /// The Path tool was chosen: the camera's picture, and what to do there.
  chosen() {
    const inst = this.animator.currentInstance();
    if (!inst) {
      this.studio.status.info('The Path tool draws an instance’s path of motion: add an instance first (+ Instance).');
      return;
    }
    if (!this.core.cameraView()) this.animator.goToFrame(this.animator.frame);
    this.studio.status.info(`Path: draw the path ${inst.id} travels along; its position keys follow it. Draw along part of it to correct that part.`);
  }

  remove() {
    const inst = this.animator.currentInstance();
    if (!inst) return false;
    const r = this.core.removeMotionPath(inst.id);
    this.studio.report(r);
    this.studio.requestFrame();
    return r.ok;
  }
}
