// The core's results as tests read them: a call that can be refused returns {ok: true},
// {ok: true, value} or {ok: false, error: "why"} (wasm/marshal.hpp). Being strict about the shape
// matters: a result is an object, so a bare `assert.ok(core.undo())` would pass on a refusal too.
import assert from 'node:assert/strict';

const label = (what, text) => (what ? `${what}: ${text}` : text);

function assertResult(r, what) {
  assert.ok(r !== null && typeof r === 'object' && typeof r.ok === 'boolean',
    label(what, `a result {ok, value?, error?}, not ${JSON.stringify(r)}`));
}

/// `r` was accepted: its value (undefined for a call with none). Fails with the core's reason.
export function ok(r, what) {
  assertResult(r, what);
  if (!r.ok) assert.fail(label(what, `refused: ${r.error}`));
  assert.equal('error' in r, false, label(what, 'an accepted result carries no error'));
  return r.value;
}

/// `r` was refused with a reason (matching `pattern`, if given): the reason.
export function refused(r, pattern, what) {
  assertResult(r, what);
  assert.equal(r.ok, false, label(what, `refused, but it was accepted (${JSON.stringify(r.value)})`));
  assert.equal(typeof r.error, 'string', label(what, 'a refusal says why'));
  assert.ok(r.error.length > 0, label(what, 'a refusal says why'));
  assert.equal('value' in r, false, label(what, 'a refusal carries no value'));
  if (pattern) assert.match(r.error, pattern, what);
  return r.error;
}
