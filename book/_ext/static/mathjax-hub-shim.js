// The Jupyter widgets HTML manager typesets labels with the MathJax 2 call
// MathJax.Hub.Queue(["Typeset", MathJax.Hub, el]); the book serves MathJax 3.
// Forward that call to MathJax 3's typesetPromise.
(function () {
  function install() {
    var mj = window.MathJax;
    if (!mj || mj.Hub) return;
    mj.Hub = {
      Queue: function (cmd) {
        var el = Array.isArray(cmd) ? cmd[2] : undefined;
        var ready = mj.startup && mj.startup.promise ? mj.startup.promise : Promise.resolve();
        ready
          .then(function () {
            return mj.typesetPromise ? mj.typesetPromise(el ? [el] : undefined) : null;
          })
          .catch(function (err) { console.warn("MathJax typeset:", err); });
      },
      Config: function () {},
    };
  }
  install();
  document.addEventListener("DOMContentLoaded", install);
})();
