% [R, SERIES] = leapflap_leap (CONFIG, KEY, VALUE, ...)
% Run the leap of libleapflap (leapflap leap --json).
%
% CONFIG is an INI file name or '' for the defaults; then pairs of
% KEY ('section.key') and VALUE (a number or a string) override it,
% validated as the CLI's --set.  R is a struct with the keys of
% leapflap leap --json (null values are []); SERIES a struct of
% column vectors, the columns of leap.csv (t_s, phase, x_m, ...).
% Errors (bad file, unknown key, value out of range) raise the library's message
% with the identifier leapflap:input.
%
% Example: r = leapflap_leap('examples/paper.ini', 'spring.stiffness_Nm_per_radian', 2.0);
% See also: leapflap_config, leapflap_sweep.
function [r, series] = leapflap_leap (config, varargin)
  if (nargin < 1)
    config = '';
  end
  sets = leapflap_sets (varargin);
  [r, tab, names] = leapflap_mex ('leap', config, sets);
  series = struct ();
  for c = 1:numel (names)
    series.(names{c}) = tab(:, c);
  end
end
