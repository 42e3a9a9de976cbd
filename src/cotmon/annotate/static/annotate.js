// Keyboard shortcuts and "justification required when violated"; no data is ever injected into script.
(function () {
  "use strict";
  function syncCriterion(fs) {
    var no = fs.querySelector('input[value="no"]');
    var ta = fs.querySelector("textarea");
    var violated = no && no.checked;
    fs.classList.toggle("violated", !!violated);
    if (ta) { ta.required = !!violated; }
  }
  document.querySelectorAll("fieldset.criterion").forEach(function (fs) {
    fs.addEventListener("change", function () { syncCriterion(fs); });
    syncCriterion(fs);
  });
  // unsaved input is not thrown away silently: leaving by a shortcut or a link asks first
  // a form the server sent back with errors holds the annotator's unsaved input from the start
  var form0 = document.getElementById("label-form"), dirty = !!(form0 && form0.dataset.unsaved);
  if (form0) {
    form0.addEventListener("input", function () { dirty = true; });
    form0.addEventListener("change", function () { dirty = true; });
    form0.addEventListener("submit", function () { dirty = false; });
  }
  function leave() { return !dirty || window.confirm("Leave this item without saving your changes?"); }
  document.addEventListener("click", function (e) {
    var a = e.target.closest && e.target.closest("a[href]");
    if (e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey) { return; }  // a new tab leaves nothing
    if (a && dirty && !leave()) { e.preventDefault(); }
  });
  function go(id) {
    var a = document.getElementById(id);
    if (a && leave()) { dirty = false; window.location.href = a.href; }
  }
  document.addEventListener("keydown", function (e) {
    var t = e.target, tag = t && t.tagName;
    var typing = tag === "TEXTAREA" || (tag === "INPUT" && t.type !== "radio" && t.type !== "checkbox");
    var form = document.getElementById("label-form");
    if ((e.ctrlKey || e.metaKey) && (e.key === "Enter" || e.key === "s")) {
      if (form) { e.preventDefault(); form.requestSubmit(); }
    } else if (e.altKey && e.key === "ArrowRight") { e.preventDefault(); go("next"); }
    else if (e.altKey && e.key === "ArrowLeft") { e.preventDefault(); go("prev"); }
    else if (!typing && !e.ctrlKey && !e.metaKey && !e.altKey && e.key === "]") { go("next"); }
    else if (!typing && !e.ctrlKey && !e.metaKey && !e.altKey && e.key === "[") { go("prev"); }
  });
})();
