% A student's own Newton-Euler recursion for the PUMA 560 (standard DH, the notes' eqs 11-23),
% dumping what it computes in the format `nelab verify` reads. It runs unchanged in MATLAB and in
% Octave (fprintf, % comments, no +=, != or endfunction):
%
%   octave --traditional --no-gui --eval student_newton_euler > mine.csv
%   nelab verify puma560 mine.csv
%
% One CSV row per state: q1..q6, qd1..qd6, qdd1..qdd6, then w, wd, vd, vcd, F, N, f, n of every
% link, named as in the notes (w2_x: ^2w_2's x; f0_x: ^0f_0's x, link 1's force at joint 1), and
% tau1..tau6, printed
% with 17 significant digits (nelab compares to 1e-6 relative). The same recursion as
% student_newton_euler.py, line for line.

function student_newton_euler()
  % PUMA 560 (Armstrong/Corke), standard DH: d, a, alpha, mass, com ^iP_ci, diag of ^ciI_i
  L.d     = [0.67183, 0, 0.15005, 0.4318, 0, 0];
  L.a     = [0, 0.4318, 0.0203, 0, 0, 0];
  L.alpha = [pi/2, 0, -pi/2, pi/2, -pi/2, 0];
  L.m     = [0, 17.4, 4.8, 0.82, 0.34, 0.09];
  L.pc    = [0 0 0; -0.3638 0.006 0.2275; -0.0203 -0.0141 0.070; 0 0.019 0; 0 0 0; 0 0 0.032]';
  L.I     = [0 0.35 0; 0.13 0.524 0.539; 0.066 0.086 0.0125; 0.0018 0.0013 0.0018; ...
             0.0003 0.0004 0.0003; 0.00015 0.00015 0.00004]';
  g = [0; 0; -9.81];
  n = 6;
  % Columns named as in the notes, by frame: w2 = ^2w_2; link i's force at joint i is
  % ^{i-1}f_{i-1}, so link 1's f and n are f0_x..., n0_x...
  keys = {'w', 'wd', 'vd', 'vcd', 'F', 'N'};
  loads = {'f', 'n'};
  header = {};
  for s = {'q', 'qd', 'qdd'}
    for i = 1:n, header{end+1} = sprintf('%s%d', s{1}, i); end
  end
  for i = 1:n
    for k = 1:numel(keys)
      for c = 'xyz', header{end+1} = sprintf('%s%d_%s', keys{k}, i, c); end
    end
  end
  for i = 1:n
    for k = 1:numel(loads)
      for c = 'xyz', header{end+1} = sprintf('%s%d_%s', loads{k}, i - 1, c); end
    end
  end
  for i = 1:n, header{end+1} = sprintf('tau%d', i); end
  fprintf('%s\n', strjoin(header, ','));
  states = {zeros(1,6), zeros(1,6), zeros(1,6);
            [pi/6 pi/4 -pi/3 pi/5 pi/4 pi/7], [0.3 -0.4 0.5 0.8 -0.6 1.0], [0.2 0.3 -0.2 0.5 0.4 -0.7];
            [0.1 -0.7 0.9 0.4 -1.1 0.6], [1.2 -0.8 0.5 1.5 -1.3 0.7], [0.4 1.1 -0.9 0.6 0.8 -1.4]};
  for s = 1:size(states, 1)
    [q, qd, qdd] = states{s, :};
    [out, tau] = recursion(L, g, q, qd, qdd);
    row = [q, qd, qdd];
    for i = 1:n
      for k = 1:numel(keys), row = [row, out.(keys{k})(:, i)']; end
    end
    for i = 1:n
      for k = 1:numel(loads), row = [row, out.(loads{k})(:, i)']; end
    end
    row = [row, tau];
    fprintf('%s\n', strjoin(arrayfun(@(x) sprintf('%.17g', x), row, 'UniformOutput', false), ','));
  end
end

function [out, tau] = recursion(L, g, q, qd, qdd)
  n = numel(q);
  z = [0; 0; 1];
  w = zeros(3, 1); wd = zeros(3, 1); vd = -g;      % ^0w_0, ^0wd_0, ^0vd_0 = -g
  for i = 1:n
    ct = cos(q(i)); st = sin(q(i)); ca = cos(L.alpha(i)); sa = sin(L.alpha(i));
    R{i} = [ct -st*ca st*sa; st ct*ca -ct*sa; 0 sa ca];           % ^{i-1}R_i
    p{i} = R{i}' * [L.a(i)*ct; L.a(i)*st; L.d(i)];                 % ^iR_{i-1} ^{i-1}P_i
    wi = R{i}' * (w + qd(i)*z);                                    % (11)
    wdi = R{i}' * (wd + qdd(i)*z + cross(w, qd(i)*z));             % (12)
    vdi = R{i}' * vd + cross(wdi, p{i}) + cross(wi, cross(wi, p{i}));  % (13)
    pc = L.pc(:, i);
    out.w(:, i) = wi; out.wd(:, i) = wdi; out.vd(:, i) = vdi;
    out.vcd(:, i) = vdi + cross(wdi, pc) + cross(wi, cross(wi, pc));  % (17)
    w = wi; wd = wdi; vd = vdi;
  end
  f = zeros(3, 1); nn = zeros(3, 1);                % ^nf_n, ^nn_n: no load at the tip
  tau = zeros(1, n);
  for i = n:-1:1
    I = diag(L.I(:, i)); pc = L.pc(:, i); wi = out.w(:, i);
    F = L.m(i) * out.vcd(:, i);                                    % (18)
    N = I * out.wd(:, i) + cross(wi, I * wi);                      % (19)
    fp = F + f;                                                    % ^iR_{i-1} ^{i-1}f_{i-1}
    np = N + nn + cross(pc + p{i}, fp) - cross(pc, f);             % ^iP_{i-1} = -p
    f = R{i} * fp; nn = R{i} * np;                                 % (20), (21)
    tau(i) = nn(3);                                                % (22)
    out.F(:, i) = F; out.N(:, i) = N; out.f(:, i) = f; out.n(:, i) = nn;
  end
end
