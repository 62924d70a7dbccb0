// window.inkbetween's skeleton and posing members (level 2): each goes through the Skeleton or
// Bone pose section as its controls do (refusals show in the status line), then draws a frame.
// Model ids default to the one the Skeleton section shows, instances to the timeline's.
import { deleteDiamond, easeDiamond, moveDiamond } from './timeline_keys.js';

export function skeletonAutomation(studio, skeleton, bonePose) {
  const core = studio.core;
  const frame = () => studio.renderNow();
  const done = (r) => { frame(); return r; };
  const model = (id) => id ?? skeleton.modelId();
  const instance = (id) => id ?? bonePose.instanceId();
  // A bone's pose key as the timeline's diamond on its row: one undoable edit of its three keys.
  const diamond = (boneId, frame, instanceId) => ({ object: instance(instanceId), property: `bone:${boneId}`, frame });
  // A refusal's reason goes to the status line; members return true or false as documented.
  const checked = (r) => done(studio.report(r));
  // Members documented as "true or the refusal" return the refusal's text.
  const trueOrWhy = (r) => done(studio.report(r) || r.error);
  const valueOr = (r, fallback) => (r.ok ? r.value : fallback);
  return {
    skeleton: (modelId) => valueOr(core.skeleton(model(modelId)), null),
    selectedBone: () => core.selectedBone(),
    selectBone: (id) => done(skeleton.selectBone(id)),
    addBone: ({ parentId = '', head = [0, 0], tail, name = '' }, modelId) => {
      const r = core.addBone(model(modelId), parentId, +head[0], +head[1], +tail[0], +tail[1], String(name));
      return done(studio.report(r) ? r.value : '');
    },
    renameBone: (boneId, name) => done(skeleton.rename(boneId, name)),
    deleteBone: (boneId) => done(skeleton.remove(boneId)),
    setBoneParent: (boneId, parentId) => done(skeleton.setParent(boneId, parentId)),
    setBoneRest: (boneId, rest) => done(skeleton.setRest(boneId, rest)),
    setBoneLimits: (boneId, limits) => done(skeleton.setLimits(boneId, limits)),
    bindPart: (partId, boneId) => done(skeleton.bindPart(partId, boneId)),
    bindCurve: (curveId, boneId) => done(skeleton.bindCurve(curveId, boneId)),
    bindSelectedCurves: (boneId) => done(skeleton.bindSelectedCurves(boneId)),
    selectedIds: () => [...core.selectedIds()],
    unbind: ({ partId = '', curveId = '' }) => done(skeleton.unbind(partId, curveId)),
    setBlend: ({ partId = '', curveId = '', secondBoneId = '', from, to }) => done(skeleton.setBlend(partId, curveId, secondBoneId, from, to)),
    addOrderOverride: (o) => done(skeleton.addOverride(o)),
    removeOrderOverride: (id) => done(skeleton.removeOverride(id)),
    setShowWeights: (on) => { core.setShowWeights(Boolean(on)); return done(true); },
    showWeights: () => core.showWeights(),
    bonePose: (boneId, instanceId) => valueOr(core.bonePose(instance(instanceId), boneId), null),
    poseBone: (boneId, pose, instanceId) => trueOrWhy(core.poseBone(instance(instanceId), boneId, +pose.yaw, +pose.pitch, +pose.roll)),
    reachFor: (endBoneId, chainLength, x, y, instanceId) => trueOrWhy(core.reachFor(instance(instanceId), endBoneId, +chainLength, +x, +y)),
    flipBend: (boneId) => done(bonePose.flipBend(boneId)),
    setIkChainLength: (n) => done(bonePose.setChainLength(n)),
    ikChainLength: () => core.ikChainLength(),
    copyPose: () => bonePose.copy(),
    pastePose: (pose) => done(bonePose.paste(pose)),
    createPartExtreme: (partId) => done(bonePose.createPartExtreme(partId)),
    moveBoneKey: (boneId, from, to, instanceId) => checked(moveDiamond(core, diamond(boneId, from, instanceId), to)),
    deleteBoneKey: (boneId, frame, instanceId) => checked(deleteDiamond(core, diamond(boneId, frame, instanceId))),
    setBoneKeyEasing: (boneId, frame, { interpolation = 'linear', tension = 0, continuity = 0, bias = 0 } = {}, instanceId) =>
      checked(easeDiamond(core, diamond(boneId, frame, instanceId), { interpolation, tension, continuity, bias })),
    partOrder: (instanceId) => valueOr(core.partOrder(instance(instanceId)), null),
    screenBones: (instanceId) => valueOr(core.screenBones(instance(instanceId)), null),
  };
}
