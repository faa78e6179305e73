/* mps2_an386.ld - memory layout of QEMU's mps2-an386 (a Cortex-M4 with FPU) for the test programs
 * of tests/cross: code and constants in the 4 MB at 0 (ZBT SSRAM1), data, bss and the stack in the
 * 4 MB at 0x20000000. QEMU loads every section where it is linked, so .data needs no copy from
 * flash, unlike on a real board. The symbols are those newlib's crt0 (rdimon.specs) reads. */
MEMORY
{
  CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(eom_m4f_reset)
SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text .text.*)
    KEEP(*(.init))
    KEEP(*(.fini))
    *(.rodata .rodata.*)
    . = ALIGN(4);
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array))
    PROVIDE_HIDDEN(__preinit_array_end = .);
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    PROVIDE_HIDDEN(__init_array_end = .);
    PROVIDE_HIDDEN(__fini_array_start = .);
    KEEP(*(SORT(.fini_array.*)))
    KEEP(*(.fini_array))
    PROVIDE_HIDDEN(__fini_array_end = .);
  } > CODE
  .ARM.extab : { *(.ARM.extab*) } > CODE
  .ARM.exidx : {
    PROVIDE_HIDDEN(__exidx_start = .);
    *(.ARM.exidx*)
    PROVIDE_HIDDEN(__exidx_end = .);
  } > CODE
  .data : { *(.data .data.*) } > RAM
  .bss (NOLOAD) : {
    . = ALIGN(4);
    __bss_start__ = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    __bss_end__ = .;
  } > RAM
  end = .;
  _end = .;
  __end__ = .;
  __stack = ORIGIN(RAM) + LENGTH(RAM);
}
