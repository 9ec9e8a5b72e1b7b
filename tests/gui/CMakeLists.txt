# GUI tests under Xvfb (label gui): the real `mien` window driven by xdotool. Each
# script uses the shared harness guilib.py, re-runs itself under xvfb-run and exits 77
# (skipped) when xvfb-run, xdotool or ImageMagick is missing.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  function(mien_gui_test name script timeout)
    add_test(NAME "gui: ${name}" COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script})
    set_tests_properties("gui: ${name}" PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT ${timeout} RESOURCE_LOCK xvfb
      ENVIRONMENT "MIEN=$<TARGET_FILE:mien>;MIEN_ASSETS=${MIEN_ASSET_DIR};MIEN_SHADERS=${MIEN_SHADER_DIR}")
  endfunction()
  # Annotate by clicks, Mix by a slider drag, undo/redo, save, quit.
  mien_gui_test(annotate_mix_save gui_annotate_mix.py 240)
  # The Teach view: six steps by keyboard for each model kind, each drawn, no label clipped.
  mien_gui_test(teach_steps gui_teach_steps.py 400)
  # kill -9 loses no completed edit (writable and read-only photo folders).
  mien_gui_test(kill_restore gui_kill_restore.py 240)
  # Issue 13: the edit journal is written by its own thread; the UI thread hands edits over.
  mien_gui_test(journal_thread gui_journal_thread.py 120)
  # Issue 13: a double click in the file dialog opens the file at once, with frames 250 ms slower.
  mien_gui_test(dialog_double_click gui_dialog_double_click.py 120)
  # Mix: the triangle / smooth warp choice changes the face, not the corners.
  mien_gui_test(mix_smooth gui_mix_smooth.py 240)
  # Auto-place (dlib) by command.
  mien_gui_test(auto_place gui_auto_place.py 240)
  # A folder of five London photos as a queue: batch Auto-place, PgDn, one point moved, 5 of 5 done.
  mien_gui_test(queue_folder gui_queue_folder.py 300)
  # Opening an 8000x8000 photo: the window keeps drawing (no frame over 100 ms) and shows progress.
  mien_gui_test(large_photo gui_large_photo.py 300)
  # The quit question's Save all: the annotation, then a dialog for the training set and
  # one for the model, then the app quits; Cancel in a dialog stops the quit.
  mien_gui_test(quit_save_all gui_quit_save_all.py 240)
  # Issue 13: three London smiles labelled happy=1 trained (averaged) and mixed; Mix on
  # the subject's neutral after annotating a smile; crowded-region zoom, labels, point
  # numbers and contours, the status bar and the side panel at 1280x800 and 640x400.
  mien_gui_test(train_smiles gui_train_smiles.py 240)
  mien_gui_test(mix_neutral gui_mix_neutral.py 240)
  mien_gui_test(view_edges gui_view_edges.py 300)
  # A new-user walk-through: Escape closes a menu, and Help fits a 640x400 window.
  mien_gui_test(menu_escape gui_menu_escape.py 120)
  # Issue 12: the Train panel's bar moves on 3,000 samples, Cancel keeps the old model
  # and applies nothing; a second training completes and equals the CLI's.
  mien_gui_test(train_cancel gui_train_cancel.py 400)
endif()
