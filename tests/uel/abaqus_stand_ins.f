C     abaqus_stand_ins.f: stand-ins for the Abaqus utility routines the
C     element calls in its Abaqus build, declared as the Abaqus manual gives
C     them, so the error path is compiled, linked and run outside Abaqus.
      SUBROUTINE STDB_ABQERR(LOP, STRING, INTV, REALV, CHARV)
      IMPLICIT REAL*8 (A-H,O-Z)
      CHARACTER*(*) STRING
      CHARACTER*8 CHARV(*)
      DIMENSION INTV(*), REALV(*)
      WRITE (*, '(A,I3,2A)') 'STDB_ABQERR LOP=', LOP, ' ', STRING
C     The message needs no substitutions: the arrays are only looked at.
      IF (LOP .EQ. 99) WRITE (*, *) INTV(1), REALV(1), CHARV(1)
      RETURN
      END

      SUBROUTINE XIT
      WRITE (*, '(A)') 'XIT called'
      STOP 3
      END
