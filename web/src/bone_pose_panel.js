// The Bone pose section (level 2, camera view with an instance shown): the selected bone's pose
// yaw / pitch / roll at the current frame (typing keys all three there, ◆ Key too), Copy pose and
// Paste pose between frames, Flip bend (a limb's joint turned round), the IK chain length the
// Pose tool drags with (1 = FK), and a new extreme of a bound part drawn as its bone sees it
// now. Refusals show the core's reason.
import { $, el, fmt, Watch } from './dom.js';
import { readNumbers } from './skeleton_text.js';

const POSE_FIELDS = { yaw: 'bone-pose-yaw', pitch: 'bone-pose-pitch', roll: 'bone-pose-roll' };

export class BonePosePanel {
  constructor(studio, animator) {
    this.studio = studio;
    this.core = studio.core;
    this.animator = animator;
    this.watch = new Watch();
    this.copied = null;  // the pose Copy pose took: [{boneId, yaw, pitch, roll}]
    this.onExtremeCreated = () => {};  // main.js: leave the camera view to draw it
  }

  bind() {
    for (const id of Object.values(POSE_FIELDS)) $(id).addEventListener('change', () => this.applyFields());
    $('bone-pose-key').addEventListener('click', () => this.applyFields());
    $('pose-copy').addEventListener('click', () => this.copy());
    $('pose-paste').addEventListener('click', () => this.paste());
    $('pose-flip-bend').addEventListener('click', () => this.flipBend());
    $('ik-chain').addEventListener('change', (e) => this.setChainLength(e.target.value));
    $('part-extreme-create').addEventListener('click', () => this.createPartExtreme($('part-extreme-part').value));
  }

  /// The timeline's instance, which the Pose tool poses too.
  instanceId() { return this.core.timelineInstance(); }

  /// Keys the bone's yaw, pitch and roll (degrees from rest) at the current frame.
  pose(boneId, { yaw, pitch, roll }) {
    return this.#check(this.core.poseBone(this.instanceId(), boneId, yaw, pitch, roll));
  }

  applyFields() {
    const bone = this.core.selectedBone();
    if (!bone) return this.#refuse('Select a bone first (click it in the Skeleton list).');
    const r = readNumbers(Object.fromEntries(Object.entries(POSE_FIELDS).map(([k, id]) => [k, $(id).value])));
    if (r.bad) return this.#refuse(`The pose's ${r.bad} must be a number (degrees).`);
    return this.pose(bone, r.values);
  }

  copy() {
    this.copied = this.core.copyPose(this.instanceId());
    this.studio.status.info(`Copied the pose of ${this.copied.length} bones.`);
    this.studio.requestFrame();
    return this.copied;
  }

  paste(pose = this.copied) {
    if (!pose) return this.#refuse('Copy a pose first.');
    return this.#check(this.core.pastePose(this.instanceId(), pose));
  }

  /// The limb ending at the bone (it and its parent) bent the other way, keyed at this frame.
  flipBend(boneId = this.core.selectedBone()) {
    if (!boneId) return this.#refuse('Select the lower bone of a limb first (click it in the Skeleton list).');
    if (!this.#check(this.core.flipBend(this.instanceId(), boneId))) return false;
    const inst = this.animator.currentInstance();
    const bones = (inst && this.core.modelInfo(inst.modelId)?.skeleton.bones) ?? [];
    const bone = bones.find((b) => b.id === boneId), parent = bones.find((b) => b.id === bone?.parentId);
    this.studio.status.info(`${parent?.name ?? 'The limb'} and ${bone?.name ?? boneId} bend the other way (keyed at frame ${fmt(this.core.currentFrame(), 0)}).`);
    return true;
  }

  setChainLength(n) {
    const v = Number(n);
    if (!Number.isInteger(v) || v < 1) return this.#refuse('The IK chain is a whole number of bones, 1 or more (1 = FK).');
    return this.#check(this.core.setIkChainLength(v));
  }

  createPartExtreme(partId) {
    if (!partId) return this.#refuse('Choose a bound part.');
    const r = this.core.createPartExtreme(this.instanceId(), partId);
    if (!this.#check(r)) return '';
    this.onExtremeCreated(r.value);
    this.studio.status.info('New extreme of the part as its bone sees it: draw it now.');
    return r.value;
  }

  /// The selected bone's pose at the frame, the chain length and the parts to draw, when the
  /// tools, the selection, the playhead, the document or the frame moved.
  refresh(state, changed) {
    const tools = state.tools;
    const inst = state.timelineInstance();
    const m = inst ? state.model(inst.modelId) : null;
    if (!this.watch.changed([m, inst, state.playhead.cameraView, tools.selectedBone, tools.ikChainLength,
      state.atFrame, this.copied])) return;
    const sk = m?.skeleton;
    const bones = sk?.bones ?? [];
    const shown = state.playhead.cameraView && bones.length > 0;
    $('bone-pose-section').hidden = !shown;
    if (!shown) return;
    const bone = bones.find((b) => b.id === tools.selectedBone) ?? null;
    const pose = bone ? state.atFrame.bonePoses.find((p) => p.boneId === bone.id) ?? null : null;
    $('bone-pose-bone').textContent = bone ? `${bone.name} · frame ${fmt(state.atFrame.frame, 0)}` : 'select a bone';
    for (const [k, id] of Object.entries(POSE_FIELDS)) {
      $(id).disabled = !pose;
      if (document.activeElement !== $(id)) $(id).value = pose ? fmt(pose[k], 2) : '';
    }
    $('bone-pose-key').disabled = !pose;
    $('pose-paste').disabled = !this.copied;
    if (document.activeElement !== $('ik-chain')) $('ik-chain').value = tools.ikChainLength;
    $('ik-chain').max = bones.length;
    const bound = sk.bindings.filter((b) => b.partId).map((b) => m.parts.find((p) => p.id === b.partId)).filter(Boolean);
    const was = $('part-extreme-part').value;
    $('part-extreme-part').replaceChildren(...bound.map((p) => el('option', { value: p.id, selected: p.id === was }, p.name)));
    $('part-extreme-create').disabled = bound.length === 0;
  }

  #refuse(message) { this.studio.status.error(message); return false; }

  #check(result) {
    const ok = this.studio.report(result);
    this.studio.requestFrame();
    return ok;
  }
}
