// particle-lab embed helper for a course page that shows a scene in an
// <iframe src=".../?scene=NAME&embed=1">. Load this file from the same
// folder as the app, then:
//
//   const lab = ParticleLab.attach(document.querySelector('iframe'), (state) => {
//     console.log(state.steps, state.observables);   // at most 4 times a second
//   });
//   lab.set({ dt: 0.25, scheme: ['rk4', 'ab3'] });   // as in the URL
//   lab.play(); lab.pause(); lab.reset(); lab.step(10);
//
// Messages the scene cannot take come back through onError (default: the
// console), clamped or ignored values through onNotes. The protocol is in
// src/web/messages.rs.
(function (global) {
  function attach(iframe, onState, onError, onNotes) {
    const send = (message) => iframe.contentWindow.postMessage(Object.assign({ target: 'particle-lab' }, message), '*');
    window.addEventListener('message', (e) => {
      if (e.source !== iframe.contentWindow || !e.data || e.data.source !== 'particle-lab') return;
      if (e.data.type === 'state' && onState) onState(e.data);
      else if (e.data.type === 'error') (onError || console.error)(e.data.message);
      else if (e.data.type === 'notes') (onNotes || console.info)(e.data.notes);
    });
    return {
      set: (params) => send({ type: 'set', params }),
      play: () => send({ type: 'play' }),
      pause: () => send({ type: 'pause' }),
      reset: () => send({ type: 'reset' }),
      step: (n) => send({ type: 'step', n: n || 1 }),
    };
  }
  global.ParticleLab = { attach };
})(window);
