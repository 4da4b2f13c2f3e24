% TEXT = leapflap_config (CONFIG, KEY, VALUE, ...)
% The effective configuration as leapflap config dump prints it: the
% defaults, then the INI file CONFIG ('' for none), then the overrides
% (pairs of 'section.key' and value), validated as the CLI validates them.
% See also: leapflap_leap.
function text = leapflap_config (config, varargin)
  if (nargin < 1)
    config = '';
  end
  text = leapflap_mex ('config', config, leapflap_sets (varargin));
end
