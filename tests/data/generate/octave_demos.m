% The six demo systems of GNU Octave's fuzzy-logic-toolkit evaluated by its own evalfis, for
% tests/data/octave_demos/<name>.csv (the reference of the .fis conformance test).
%
%   cd tests/data && octave-cli --quiet generate/octave_demos.m
%
% For each demo .fis of the installed toolkit (cubic_approximator, heart_disease_risk,
% investment_portfolio, linear_tip_calculator, mamdani_tip_calculator, sugeno_tip_calculator):
% a grid over the input ranges (101 points for one input, 11 x 11 for two, both ends included)
% and 100 uniform random points inside the ranges (rand('twister', 20261213)), evaluated with
% evalfis at 101 points (the toolkit's default). Header: the input names, then the output names,
% as the .fis writes them. Every number is printed with %.17g.
%
% Every point lies inside the ranges (the toolkit stops with an error outside them). A point where
% evalfis stops with an error (a Sugeno system where no rule fires) or returns NaN (a Mamdani
% system where no rule fires) would be left out and counted on stdout; with these demos none is.
pkg load fuzzy-logic-toolkit
info = pkg('list', 'fuzzy-logic-toolkit');
demo_dir = info{1}.dir;
names = {'cubic_approximator', 'heart_disease_risk', 'investment_portfolio', ...
         'linear_tip_calculator', 'mamdani_tip_calculator', 'sugeno_tip_calculator'};
rand('twister', 20261213);
for k = 1:numel(names)
  fis = readfis(fullfile(demo_dir, [names{k} '.fis']));
  n = numel(fis.input);
  lo = zeros(1, n);
  hi = zeros(1, n);
  for j = 1:n
    lo(j) = fis.input(j).range(1);
    hi(j) = fis.input(j).range(2);
  end
  if n == 1
    m = 101;
  else
    m = 11;
  end
  axes = cell(1, n);
  for j = 1:n
    axes{j} = linspace(lo(j), hi(j), m);
  end
  grids = cell(1, n);
  [grids{:}] = ndgrid(axes{:});
  pts = zeros(numel(grids{1}), n);
  for j = 1:n
    pts(:, j) = grids{j}(:);
  end
  r = rand(100, n);
  pts = [pts; repmat(lo, 100, 1) + r .* repmat(hi - lo, 100, 1)];
  out = fopen(fullfile('octave_demos', [names{k} '.csv']), 'w');
  header = {};
  for j = 1:n
    header{end + 1} = fis.input(j).name;
  end
  for j = 1:numel(fis.output)
    header{end + 1} = fis.output(j).name;
  end
  fprintf(out, '%s\n', strjoin(header, ','));
  skipped = 0;
  for i = 1:rows(pts)
    try
      y = evalfis(pts(i, :), fis, 101);
    catch
      skipped++;
      continue;
    end
    if any(isnan(y))
      skipped++;
      continue;
    end
    row = [pts(i, :), y];
    fprintf(out, '%s\n', strjoin(arrayfun(@(v) sprintf('%.17g', v), row, 'UniformOutput', false), ','));
  end
  fclose(out);
  printf('%s: %d points, %d left out\n', names{k}, rows(pts) - skipped, skipped);
end
