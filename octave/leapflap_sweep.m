% [CSV, T] = leapflap_sweep (CONFIG, STAGE, VARY, THREADS, KEY, VALUE, ...)
% Run a sweep: STAGE 'aero', 'leap', 'flight' or 'full'; VARY a cell
% array of axes 'section.key=a:b:n' or 'section.key=v1,v2'; THREADS OpenMP
% threads (0: the default); then override pairs as in leapflap_leap.  CSV is
% the text of sweep.csv as leapflap sweep writes it; T a struct of its
% numeric columns (empty cells NaN).
% See also: leapflap_leap.
function [csv, t] = leapflap_sweep (config, stage, vary, threads, varargin)
  if (nargin < 4)
    threads = 0;
  end
  csv = leapflap_mex ('sweep', config, leapflap_sets (varargin), stage, vary, threads);
  if (nargout > 1)
    lines = strsplit (strtrim (csv), "\n");
    names = strsplit (lines{1}, ',');
    t = struct ();
    for c = 1:numel (names)
      col = zeros (numel (lines) - 1, 1);
      for i = 2:numel (lines)
        cells = strsplit (lines{i}, ',');
        if (c <= numel (cells))
          v = str2double (cells{c});
        else
          v = NaN;
        end
        col(i - 1) = v;
      end
      t.(matlab.lang.makeValidName (names{c})) = col;
    end
  end
end
