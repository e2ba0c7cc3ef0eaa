# man/meson.build - install the pages and a link for every .Nm name; the
# same checks as man/man.mk.
man_sh = find_program('sh')
man3_pages = files('man3/zerotwo.3', 'man3/zt_get_1d.3',
  'man3/zt_sample_1d.3', 'man3/zt_sampler_create.3', 'man3/zt_sobol02.3',
  'man3/zt_start_pixel.3',
  'man3/zt_status_string.3')
man_pages = man3_pages + files('man7/zerotwo.7')
# The tools' pages, whichever exist.
foreach p : ['man1/zt-pattern.1', 'man1/zt-points.1', 'man1/zt-render.1']
  if fs.exists(p)
    man_pages += files(p)
  endif
endforeach

install_man(man_pages)

# names.sh prints "PAGE NAME" for every .Nm; each NAME other than the
# page's own gets a symlink NAME.N -> PAGE in the page's section.
man_names = run_command(man_sh, files('names.sh'), man_pages, check : true)
foreach line : man_names.stdout().strip().split('\n')
  parts = line.split(' ')
  base = fs.name(parts[0])
  sec = base.split('.')[-1]
  if parts[1] + '.' + sec != base
    install_symlink(parts[1] + '.' + sec, pointing_to : base,
      install_dir : get_option('mandir') / 'man' + sec)
  endif
endforeach

test('man-lint', man_sh, args : [files('check_lint.sh'), man_pages])
test('man-render', man_sh, args : [files('check_render.sh'), man_pages])
test('man-names', man_sh, args : [files('check_names.sh'), map, man3_pages])
test('man-synopsis', man_sh,
  args : [files('check_synopsis.sh'), files('../include/zerotwo.h'), map,
          man3_pages])
test('man-example', man_sh,
  args : [files('check_example.sh'), files('man3/zerotwo.3'),
          meson.current_build_dir() / 'example', ' '.join(cc.cmd_array()),
          meson.project_source_root() / 'include', meson.project_build_root()],
  depends : zerotwo.get_shared_lib())
test('man-install', man_sh,
  args : [files('check_install.sh'), meson.current_build_dir() / 'install-test',
          man_pages])
