// Injected by run_browser_test.cmake into a copy of a report's index.html (the report's own page
// holds no script): opens every collapsed section, loads every figure, then records in a
// #page-check element whether each figure decoded, any script error, and whether anything is
// wider than the window (the page, or a table's frame that would have to scroll).
(function () {
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message)); });
  function record() {
    var images = Array.prototype.slice.call(document.images);
    var broken = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                       .map(function (i) { return 'broken image ' + i.getAttribute('src'); });
    var wide = [];
    var page = document.documentElement.scrollWidth;
    if (page > window.innerWidth) wide.push('the page is ' + page + ' px wide');
    var frames = document.querySelectorAll('div.frame, pre, figure');
    for (var k = 0; k < frames.length; ++k)
      if (frames[k].scrollWidth > frames[k].clientWidth + 1)
        wide.push((frames[k].previousElementSibling ? frames[k].previousElementSibling.textContent
                                                    : frames[k].tagName).slice(0, 60) +
                  ': ' + frames[k].scrollWidth + ' px in ' + frames[k].clientWidth);
    var problems = errors.concat(broken, wide);
    var check = document.createElement('div');
    check.id = 'page-check';
    check.setAttribute('data-status', problems.length ? 'error: ' + problems.join('; ') : 'ok');
    check.setAttribute('data-images', String(images.length));
    check.setAttribute('data-width', String(window.innerWidth));
    document.body.appendChild(check);
  }
  window.addEventListener('load', function () {
    var details = document.getElementsByTagName('details');
    for (var i = 0; i < details.length; ++i) details[i].open = true;
    var images = Array.prototype.slice.call(document.images);
    Promise.all(images.map(function (img) {
      img.loading = 'eager';
      if (img.complete && img.naturalWidth > 0) return Promise.resolve();
      return new Promise(function (done) {
        img.addEventListener('load', done);
        img.addEventListener('error', done);
      });
    })).then(record);
  });
})();
